// Cells split without moving the surface: polygons into triangles (a quad-dominant mesh can be mapped) and
// triangles into four (a coarse mesh gets the triangles its chart boundaries need). The points stay where
// they are, the orientation stays, and the cells' order is kept (a cell's pieces take its place).
#pragma once

#include "Mesh/SurfaceMesh.h"

namespace polycube
{

struct TriangulationReport
{
  int polygons = 0;  // polygons of more than three points that were split
  int triangles = 0; // the triangles made of them
  int largest = 0;   // the most points one of them had
};

// Ear clipping in each polygon's own plane (its Newell normal), always cutting the ear whose triangle has the
// largest smallest angle, so a quad is cut along the diagonal that gives the better triangles. The triangles
// keep the polygon's orientation; triangles stay as they are and cell order is kept (a polygon's triangles
// take its place). `sourceCell`, when given, is updated to name each new triangle's original cell. Throws
// InputError naming the cell when a polygon has no ear (it folds onto itself in its plane).
TriangulationReport TriangulatePolygons(SurfaceMesh& mesh, std::vector<int>* sourceCell = nullptr);

// Every triangle split into four at its edges' midpoints (a point per edge, shared by both sides, numbered
// after the existing points in the order the edges are met): the surface does not move. Throws InputError
// on a cell that is not a triangle.
void SplitTrianglesInFour(SurfaceMesh& mesh);

} // namespace polycube
