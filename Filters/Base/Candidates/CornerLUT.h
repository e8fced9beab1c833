// Is a pair's direction internal to the solid at one of its corners? The thesis's look-up tables
// (tables 4.1-4.4) for corners where three faces meet, and a local point-in-solid test for every other case.
//
// The tables index faces A, B, C with "+" when the direction d is concordant with the face's outward
// normal (d . n > 0). Face A is the one the tables single out:
//   case 1 (three convex edges)  and case 2 (three concave): the order does not matter;
//   case 3 (two convex, one concave): A is the face NOT on the concave edge;
//   case 4 (one convex, two concave): A is the face NOT on the convex edge.
// Table 4.3 (case 3) is missing from the thesis; derived by the same rule (the solid is the three octants
// behind A's plane that are not in front of both B and C):
//   A B C: +++ E, ++- E, +-+ E, +-- E, -++ E, -+- I, --+ I, --- I.
// Table 4.4 (case 4) is its complement in this sense: the five octants behind A's plane, or in front of A's
// plane but behind both B and C. Directions with a zero component (pairs level on an axis) and corners of
// other types use the local test (a point a short step along d, with the zero components perturbed both
// ways: internal when one of those points is inside).
#pragma once

#include "Polycube/Polycube.h"

#include <array>

namespace polycube
{

// The faces (A, B, C) of a corner of type 1-4, A first as above. Requires corner.faces/edges of size 3.
std::array<int, 3> CornerLUTFaces(const Polycube& pc, int corner);

// Table lookup: `plus[k]` is true when d is concordant with face k's normal (k = A, B, C).
bool LUTInternal(CornerType type, const std::array<bool, 3>& plus);

// d internal at `corner`? Uses the tables when they apply (corner type 1-4 and no zero component of d),
// else the local test. `step` is the local test's distance (a fraction of the shortest edge).
bool DirectionInternal(const Polycube& pc, int corner, const Vec3& d, double step);

// The local test alone (for checking the tables against it).
bool DirectionInternalLocal(const Polycube& pc, int corner, const Vec3& d, double step);

} // namespace polycube
