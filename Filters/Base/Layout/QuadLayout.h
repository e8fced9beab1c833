// The quad layout (base complex) of a closed quad mesh: singular vertices (valence != 4), separatrices traced
// from them straight through regular vertices until a singular vertex, and the patches they cut out.
// Its patch count is the thesis's "# quad" (chapter 6).
#pragma once

#include "Layout/QuadMesh.h"

#include <vector>

namespace polycube
{

struct QuadLayout
{
  std::vector<int> valence;                    // per point: number of incident edges
  std::vector<int> patchOfQuad;                // per quad
  int numberOfPatches = 0;
  int numberOfSingular = 0;
  std::vector<std::vector<int>> separatrices;  // point chains, singular vertex to singular vertex
  std::vector<char> patchIsRectangle;          // per patch: a disk with four corners and a regular inside
  int nonRectangularPatches = 0;
  std::vector<int> patchColor;                 // per patch: greedy colour, neighbouring patches differ
};

QuadLayout ComputeQuadLayout(const QuadMesh& mesh);

} // namespace polycube
