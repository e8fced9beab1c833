// The base complex of a polycube's hex mesh: its blocks, counted so that the count can be checked.
//
// An edge of the hex mesh is singular when it is on the boundary with valence != 2 or inside with valence
// != 4 (valence: the hexahedra around it). On a lattice every inner edge has four hexahedra, so the singular
// edges are the polycube's edges: valence 1 along convex ones, 3 along concave ones. Separating sheets start
// at the inner faces incident to a singular edge (the two faces of each concave edge's three hexahedra that
// are inside) and grow within their plane across regular inner edges until they reach a singular edge or the
// boundary: in a lattice plane, a sheet is a 4-connected region of inner faces with an inner face next to a
// boundary face of that plane. Blocks are the connected components of hexahedra across inner faces that are
// not on a sheet. Every angle of a block's boundary is then at most 90 degrees (a sheet leaves each concave
// edge on both sides, and sheets end only on the boundary), so every block is a cuboid of cells: checked on
// every run. The count is the same on every lattice through the corner planes (the extra planes hold no
// sheet), so CornerPlanes, the coarsest, counts at the least cost.
#pragma once

#include "Layout/HexLattice.h"

#include <array>
#include <cstdint>
#include <vector>

namespace polycube
{

struct HexBlock
{
  std::array<int64_t, 3> low{ 0, 0, 0 }, high{ 0, 0, 0 }; // the cuboid of lattice cells [low, high)
  int64_t cells = 0;
};

// A straight run of singular hex-mesh edges of one valence along one lattice line.
struct SingularRun
{
  int axis = 0;
  std::array<int64_t, 3> start{ 0, 0, 0 }; // lattice point where it starts
  int64_t length = 0;                      // in lattice edges
  int valence = 0;                         // 1 convex, 3 concave
};

struct HexBaseComplex
{
  int64_t numberOfHexahedra = 0;
  int64_t numberOfBlocks = 0;
  int64_t numberOfSingularEdges = 0; // hex-mesh edges
  int64_t numberOfSheets = 0;        // separating sheets (connected, planar)
  std::vector<HexBlock> blocks;      // in the order of their first cell
  std::vector<int> blockColor;       // per block: greedy colour, blocks sharing a face differ
  std::vector<int32_t> blockOfCell;  // per lattice cell (-1 outside); only when asked
  std::vector<SingularRun> singularRuns;
};

// Throws InputError when two hexahedra meet only along an edge (a non-manifold polycube) and std::logic_error
// when a block is not a cuboid (a bug).
HexBaseComplex ComputeHexBaseComplex(const HexLattice& mesh, bool keepBlockOfCell);

// The blocks of a polycube's hex mesh, on its corner planes (the cheapest lattice; the same count as any).
int64_t HexBlocks(const Polycube& polycube);

} // namespace polycube
