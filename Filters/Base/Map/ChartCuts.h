// Straight cuts inside the charts from their reflex corners (issue 25, "deformation"): the mean-value
// embedding of a chart's inside cannot fold when the chart's polygon is convex, and a polycube face's
// polygon is convex once it is cut along the extension of one side at each reflex corner. For each reflex
// corner K of a chart (its boundary turns away from the inside there), the side that ends at K is extended
// across the chart to the first side it meets; the mesh path inside the chart from K to the boundary point
// nearest that hit (Dijkstra on edge lengths) is put on that line, spread by its arc length, and fixed like
// a boundary. A cut that would need a boundary point to leave its place between its neighbours, or that
// finds no path, is not made.
#pragma once

#include "Map/ChartLayout.h"
#include "Mesh/SurfaceMesh.h"

#include <vector>

namespace polycube
{

// `polycube` holds the placed planes and boundaries (steps 1 and 2 of DeformToPolycube); `known[axis][p]`
// says which coordinates are placed. Places the cut vertices (both in-plane coordinates, marked known) and
// returns, per point, whether it lies on a cut.
std::vector<char> CutAtReflexCorners(const SurfaceMesh& model, const Charts& charts, SurfaceMesh& polycube,
  std::vector<char> known[3]);

} // namespace polycube
