// A polycube's surface as triangles from its structure alone: each face polygon (with its holes)
// triangulated on its plane by a constrained Delaunay triangulation of its loop corners (CGAL). Every
// polycube edge joins two consecutive corners of both its faces' loops and no corner lies inside it, so the
// faces' triangulations meet edge to edge; the surface has one point per corner and O(corners) triangles,
// whatever the number of planes (the corner-plane grid would have far more).
#pragma once

#include "Mesh/HausdorffDistance.h"
#include "Mesh/SurfaceMesh.h"
#include "Polycube/Polycube.h"

#include <vector>

namespace polycube
{

// Points are the corners (same ids and positions); triangles counter-clockwise seen from outside. Throws
// InputError when a face is not on one plane or its loops are not axis-aligned polygons.
// `triangleFace`, when given, receives each triangle's polycube face.
SurfaceMesh PolycubeSurface(const Polycube& polycube, std::vector<int>* triangleFace = nullptr);

// The symmetric Hausdorff distance between two polycubes' surfaces (CGAL, Mesh/HausdorffDistance), to within
// `relativeErrorBound` times the first one's bounding-box diagonal.
HausdorffResult PolycubeHausdorffDistance(
  const Polycube& a, const Polycube& b, double relativeErrorBound = kDefaultRelativeErrorBound);

// The bounding-box diagonal of a polycube's corners.
double PolycubeDiagonal(const Polycube& polycube);

} // namespace polycube
