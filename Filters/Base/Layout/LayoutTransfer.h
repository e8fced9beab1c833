// Carrying a layout from the optimised polycube back to the model the polycube was made from, in two maps:
//
// 1. the output polycube to the input polycube (same corners, edges and faces; planes moved): each face
//    triangulated on the input (a constrained Delaunay triangulation of its corners), the same triangles
//    taken on the output face, and a point's barycentric coordinates in its output triangle applied to the
//    input triangle. Polycube edges are triangle edges on both of their faces and map linearly on both, so
//    the map is continuous across faces;
// 2. the input polycube's dense surface (the polycube map's output: vertex i of it is vertex i of the
//    model) to the model: a point located in its triangle of the dense surface, on its face, is placed on
//    the model's triangle with the same vertices at the same barycentric coordinates.
#pragma once

#include "Mesh/SurfaceMesh.h"
#include "Polycube/Polycube.h"

#include <array>
#include <vector>

namespace polycube
{

// Locates points on a surface whose cells each lie on an axis-aligned plane (a polycube's faces), face by
// face, in the face's own 2D frame: a bucket grid per face, exact barycentric tests with a small tolerance,
// and the nearest triangle of the face when none contains the point (counted). Polygons are fanned.
class FaceLocator
{
public:
  struct Location
  {
    std::array<int, 3> points{ -1, -1, -1 }; // the triangle's points in the surface
    std::array<double, 3> weights{ 0, 0, 0 }; // barycentric, each in [0, 1], summing to 1
    int cell = -1;                            // the surface cell the triangle is part of
    double distance = 0.0;                    // in the face plane, from the point to the triangle (0 inside)
  };

  // cellFace: each cell's face (0..numberOfFaces-1, or -1 to leave it out); faceAxis: each face's normal axis.
  FaceLocator(const SurfaceMesh& surface, const std::vector<int>& cellFace, const std::vector<int>& faceAxis);
  // Throws InputError when the face has no triangle.
  Location Locate(int face, const Vec3& point) const;

private:
  struct Triangle
  {
    std::array<int, 3> points;
    int cell;
    std::array<double, 2> a, b, c; // in the face's (u, w) frame
  };
  struct FaceIndex
  {
    int axis = 0;
    double u0 = 0, w0 = 0, cellSize = 1;
    int nu = 1, nw = 1;
    std::vector<Triangle> triangles;
    std::vector<std::vector<int>> buckets; // triangles overlapping each bucket (u fastest)
  };
  std::vector<FaceIndex> Faces;
};

// Map 1: points on the output polycube's faces to the input polycube (both in the same coordinates).
class PolycubeDeformationMap
{
public:
  // Throws InputError when the two polycubes do not have the same corners, edges and faces.
  PolycubeDeformationMap(const Polycube& output, const Polycube& input);
  // `point` lies on face `face` of the output polycube.
  Vec3 ToInput(int face, const Vec3& point) const;
  // Points so far that fell in no output triangle of their face (nearest triangle used): thesis outputs on a
  // coarse grid can fold a face's triangles; 0 for plane merging's (planes keep their order).
  int Unlocated() const { return this->UnlocatedPoints; }

private:
  std::vector<Vec3> InputCorners;
  FaceLocator Locator;
  mutable int UnlocatedPoints = 0;
};

// Map 2 as a whole: every point (each with its face) of the input polycube's dense surface placed on the
// model. `densePointOfModel`: per dense-surface point, the model point it is (InputPointId).
struct ModelPlacement
{
  std::vector<Vec3> points;     // on the model
  int unlocated = 0;            // points that fell in no dense triangle of their face (nearest used)
  double largestDistance = 0.0; // the largest in-plane distance of those to their triangle
};
ModelPlacement PlaceOnModel(const std::vector<Vec3>& pointsOnPolycube, const std::vector<int>& pointFace,
  const SurfaceMesh& denseSurface, const std::vector<int>& denseCellFace, const std::vector<int>& faceAxis,
  const std::vector<int>& densePointOfModel, const std::vector<Vec3>& modelPoints);

} // namespace polycube
