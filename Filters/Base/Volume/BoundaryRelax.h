// The hex mesh's boundary quads evened out on the model before its inside is solved for. The surface map puts
// them where the quad layout's are, and where it is most distorted (ears, fins, squeezed charts) they arrive
// as slivers or folded; the padding hexahedra on them then start inverted, and the volume's untangling, which
// moves a boundary point by a quarter of its shortest hexahedron edge a round, cannot carry them far enough.
// Here only the boundary moves, cheaply: the 2D foldover-free energy of Garanzha et al. (the map's, the hex
// untangler's) over the four corners of every boundary quad, each against a right angle between sides of
// their polycube lengths (scaled to the model's area), the given boundary points sliding on the model (and
// along its sharp features: Volume/SurfaceSliding, the reach a quarter of a point's shortest quad edge).
#pragma once

#include "Common/Vec3.h"
#include "Volume/HexPadding.h"
#include "Volume/ModelSurface.h"

#include <functional>
#include <vector>

namespace polycube
{

struct BoundaryRelaxResult
{
  int rounds = 0;           // foldover-free rounds run
  double leastBefore = 0;   // the smallest quad corner det J (relative to its target) before and after
  double leastAfter = 0;
};

// `quads`: the hex mesh's boundary quads (outward, Volume/HexPadding); `reference`: its points in polycube
// space; `model`: the same points on the model, moved in place for the `sliding` ones (which must be quad
// points; `followsFeature`: Volume/SurfaceSliding's). `progress(round, least)`: before each round but the first.
BoundaryRelaxResult RelaxBoundaryOnModel(const std::vector<BoundaryQuad>& quads, const std::vector<Vec3>& reference,
  std::vector<Vec3>& model, const ModelSurface& surface, const std::vector<int>& sliding,
  const std::vector<char>& followsFeature, int rounds,
  const std::function<void(int, double)>& progress = nullptr);

} // namespace polycube
