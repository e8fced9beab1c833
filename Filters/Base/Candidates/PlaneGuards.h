// The anti-collapse guards of plane merging: pairs of faces of one axis, at different coordinates, that face
// each other along their axis — some line parallel to the axis meets both faces' closed polygons with no
// face of that axis between them (edges along the axis, slabs, gaps, faces that only touch in projection).
// Moving two such faces onto one plane would make the surface collapse or touch itself there; faces that
// face nothing in between can share a plane without changing the polycube's combinatorics. Exact (on the
// planes' order), independent of any distance.
#pragma once

#include "Polycube/Polycube.h"

#include <vector>

namespace polycube
{

struct PlaneGuard
{
  int axis = -1;
  int faces[2] = { -1, -1 }; // faces[0] has the smaller coordinate
  Vec3 point{ 0, 0, 0 };     // a point of faces[0] from which the axis line meets faces[1] (for viewing)
};

// Sorted by (axis, faces[0], faces[1]). Throws InputError when the structure is not a polycube (as RankPlanes).
std::vector<PlaneGuard> ComputePlaneGuards(const Polycube& polycube);

} // namespace polycube
