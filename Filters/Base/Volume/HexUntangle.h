// The hex mesh's inner points in the model: first where the graph Laplacian of its edges puts them with the
// boundary fixed (a harmonic extension), then moved until every corner of every hexahedron is positively
// oriented and the corners are as close to their target shapes as the boundary lets them be: the
// foldover-free energy of Garanzha et al. 2021 (the one Map/Untangle uses on triangles), in 3D, over the eight
// corners of each hexahedron,
//   sum_c v_c [(1 - theta) |J_c|^2 / chi(det J_c, eps)^(2/3) + theta (det J_c^2 + 1) / chi(det J_c, eps)],
// J_c the map from the corner's target frame (three edges at right angles, of their polycube lengths scaled to
// the model's volume) to the same frame in the model, chi(d, eps) = (d + sqrt(eps^2 + d^2)) / 2, with the same
// eps schedule. Boundary points may slide on the model meanwhile. A hex mesh whose eight corner frames are
// positive has no inverted hexahedron.
#pragma once

#include "Mesh/HexahedralMesh.h"
#include "Volume/ModelSurface.h"

#include <functional>
#include <vector>

namespace polycube
{

// Solves for the points with movable[p] != 0, the others fixed at `model`'s positions.
void HarmonicHexExtension(const HexahedralMesh& topology, const std::vector<char>& movable,
  std::vector<Vec3>& model);

struct UntangleResult
{
  int rounds = 0;             // foldover-free rounds run
  double smallestCorner = 0;  // the smallest corner det J at the end (> 0: nothing folded)
};

// `reference`: the hex mesh in polycube space (its points give the corners' shapes); `model`: the same
// points' model positions, moved in place for the movable ones (3 unknowns each) and the sliding ones (2
// each, on `surface`, Volume/SurfaceSliding; they must not be movable; `followsFeature` per point, empty:
// all). `scale`: the reference's length unit in the model (cube root of the model's volume over the
// polycube's). `rounds`: the most foldover-free rounds; it stops earlier
// once nothing is folded and the energy stops falling. `progress(round, least)`: before each round but the
// first, with the smallest corner det J (relative to its target) so far. `hexWeight`: per hexahedron, a factor
// of its corners' weights (null: 1; Volume/WorstHexahedra weighs the poor ones more).
UntangleResult UntangleHexMesh(const HexahedralMesh& reference, const std::vector<char>& movable, double scale,
  std::vector<Vec3>& model, int rounds, const ModelSurface* surface = nullptr,
  const std::vector<int>& sliding = {}, const std::vector<char>& followsFeature = {},
  const std::function<void(int, double)>& progress = nullptr, const std::vector<double>* hexWeight = nullptr);

} // namespace polycube
