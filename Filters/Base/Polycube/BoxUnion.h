// Generated polycubes with a known structure: random unions of boxes on a lattice whose planes are unevenly
// spaced (intervals from 1% of a cell to two cells, so no uniform lattice holds them), repaired into a
// closed manifold solid, with every lattice point on the boundary a vertex (extra vertices along edges and
// inside faces) and every face plane then moved by a random offset. Box unions of genus 0 to 3 have faces
// with holes, thin slabs and faces of one axis meeting at a point: what real polycube maps give, and what
// the Data set's voxel polycubes alone do not.
#pragma once

#include "Common/ParameterRange.h"
#include "Mesh/SurfaceMesh.h"

#include <cstdint>

namespace polycube
{

struct BoxUnionOptions
{
  int cells = 6;              // lattice intervals per axis
  int boxes = 5;              // boxes and bars in the union
  int genus = -1;             // wanted genus (0..3), -1 any: seeds are tried from `seed` on until one has it
  double thinSlabs = 0.15;    // probability that a lattice interval is 1% of a cell
  double planeJitter = 0.2;   // offset of each face plane, at most this fraction of its smaller neighbouring interval
  bool triangulate = true;    // split every boundary square in two triangles
  uint64_t seed = 1;
};

namespace BoxUnionRange
{
constexpr ParameterRange cells{ 1, 64 };
constexpr ParameterRange boxes{ 1, 1000 };
constexpr ParameterRange genus{ -1, 3 };
constexpr ParameterRange thinSlabs{ 0.0, 1.0 };
constexpr ParameterRange planeJitter{ 0.0, 0.5, true, false }; // half an interval would let planes meet
}

struct BoxUnionReport
{
  int genus = 0;
  uint64_t seed = 0;         // the seed that gave the result (differs from the option when genus was asked)
  long solidCells = 0;
  int jitterPlanes = 0;
};

// Throws InputError for out-of-range options, or when no seed among the 1000 tried gives the asked genus.
SurfaceMesh MakeBoxUnion(const BoxUnionOptions& options, BoxUnionReport* report = nullptr);

} // namespace polycube
