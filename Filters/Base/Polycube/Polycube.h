// The polycube structure every filter works on: corners, straight edges between them, and planar
// axis-aligned faces bounded by loops of corners. Plain data, no VTK.
#pragma once

#include "Common/Vec3.h"

#include <vector>

namespace polycube
{

// Corner classification by the dihedral angles of its three edges (thesis 4.1.2, figures 4.3-4.6).
enum class CornerType : int
{
  Other = 0,            // more than three faces meet (the LUTs do not apply)
  ThreeConvex = 1,      // LUT case 1 (table 4.1)
  ThreeConcave = 2,     // LUT case 2 (table 4.2)
  TwoConvexOneConcave = 3, // LUT case 3 (table 4.3, derived: see CornerLUT)
  OneConvexTwoConcave = 4  // LUT case 4 (table 4.4)
};
const char* CornerTypeName(CornerType type);

struct PolycubeCorner
{
  Vec3 position{ 0, 0, 0 }; // world coordinates, on the planes of the incident faces
  int surfacePoint = -1;    // id of the point in the cleaned dense surface
  CornerType type = CornerType::Other;
  std::vector<int> faces; // incident faces, counter-clockwise around the outward normal
  std::vector<int> edges; // incident polycube edges, same cyclic order
};

struct PolycubeEdge
{
  int corners[2] = { -1, -1 }; // in the direction the loop of faces[0] traverses it
  int axis = -1;               // the axis the edge is parallel to
  int faces[2] = { -1, -1 };   // faces[0] has the edge on its loop in corners[0]->corners[1] order
  bool convex = true;          // dihedral angle between the two faces, seen from inside the solid
};

struct PolycubeFace
{
  int label = -1;          // 0:+x 1:-x 2:+y 3:-y 4:+z 5:-z
  double coordinate = 0.0; // the plane: x, y or z = coordinate (world units)
  // loops[0] is the outer loop, then the holes; each is a cyclic list of corner ids, counter-clockwise
  // seen from outside (so holes run clockwise in the face's own frame).
  std::vector<std::vector<int>> loops;
};

struct Polycube
{
  std::vector<PolycubeCorner> corners;
  std::vector<PolycubeEdge> edges;
  std::vector<PolycubeFace> faces;
  int genus = 0;
};

} // namespace polycube
