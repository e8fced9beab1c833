// The base complex (quad layout) of a polycube's surface, computed from its faces and planes, without
// building the quad mesh: the product's patch count in one place.
//
// On any grid through the corner planes (the unit grid of an integer polycube, or the corner-plane grid of
// any polycube) every grid vertex has valence 4 but the corners whose face angles do not add up to four right
// angles: those are the singular vertices. Separatrices leave every singular corner along each of its grid
// directions and run straight on (across faces, through regular corners) to a singular corner: straight
// traces across the faces' rectangles, found with one ray query per face crossed. Every patch of such a
// layout is a rectangle (a disk whose inside is regular, with four corners: Gauss-Bonnet, since a
// separatrix never ends at a regular vertex), so the patches are counted by their corners:
//   patches = (sum of the singular valences) / 4 + (points where two separatrices cross).
// Costs grow with the layout (corners, separatrix segments), not with the quads of a fine grid.
#pragma once

#include "Polycube/Polycube.h"

#include <cstdint>
#include <vector>

namespace polycube
{

struct BaseComplex
{
  int64_t numberOfPatches = 0;
  int numberOfSingular = 0;            // singular corners (valence != 4)
  int64_t numberOfCrossings = 0;       // regular points where two separatrices cross
  std::vector<int> cornerValence;      // per corner: quad edges at it (the face angles in right angles)
  // Per separatrix: its points, singular corner to singular corner, in the polycube's own coordinates
  // (filled when asked for).
  std::vector<std::vector<Vec3>> separatrices;
  int64_t numberOfSeparatrices = 0;
};

// Throws InputError when the structure is not a closed polycube surface (a face off its plane, a loop edge
// that is not axis-aligned or not shared by two faces, faces that do not form one fan around a corner).
BaseComplex ComputeBaseComplex(const Polycube& polycube, bool withSeparatrices = false);

// The layout's patch count (the thesis's "# quad"), the same on every grid through the corner planes.
int64_t LayoutPatches(const Polycube& polycube);

} // namespace polycube
