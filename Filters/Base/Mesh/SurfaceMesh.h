// A polygon surface as plain arrays, its cleaning and its topological checks (closed, manifold, oriented).
#pragma once

#include "Common/Vec3.h"

#include <string>
#include <vector>

namespace polycube
{

struct SurfaceMesh
{
  std::vector<Vec3> points;
  std::vector<std::vector<int>> polygons; // point ids, counter-clockwise seen from outside when oriented
};

struct Bounds
{
  Vec3 min{ 0, 0, 0 };
  Vec3 max{ 0, 0, 0 };
  double Diagonal() const { return Norm(max - min); }
  double LongestSide() const;
};
Bounds ComputeBounds(const std::vector<Vec3>& points);

struct CleanReport
{
  int mergedPoints = 0;           // input points merged into another within the tolerance
  int droppedDegenerateCells = 0; // cells with fewer than 3 distinct points or zero area
  int unusedPoints = 0;           // points no cell uses (dropped)
  std::vector<int> sourceCell;    // for each output cell, its input cell id
  std::vector<int> sourcePoint;   // for each output point, the input point it was made from
};

// Merges points closer than relativeTolerance * (bounding-box diagonal) — the first point in input order is
// kept, so the result is deterministic — and drops degenerate cells. Throws InputError on empty input,
// NaN/inf coordinates, bad point ids, or a cell that visits a point twice.
SurfaceMesh CleanSurface(const SurfaceMesh& input, double relativeTolerance, CleanReport* report);

// Edge adjacency of a polygon mesh: for cell c and its k-th edge (polygons[c][k] -> polygons[c][k+1]),
// the neighbouring cell across it. Built by CheckClosedManifold, which guarantees exactly one neighbour.
struct EdgeAdjacency
{
  std::vector<std::vector<int>> neighborCell;
  std::vector<std::vector<int>> neighborEdge; // the edge index of the shared edge inside the neighbour
};

// Checks that the mesh is one closed, edge- and vertex-manifold, consistently oriented surface and returns
// its adjacency. Throws InputError naming the first offending edge, point or cell.
// `ids`, when given, translates cell and point ids in messages back to the user's input ids.
EdgeAdjacency CheckClosedManifold(const SurfaceMesh& mesh, const CleanReport* ids = nullptr);

// Signed enclosed volume (positive when normals point outwards).
double SignedVolume(const SurfaceMesh& mesh);

// Newell normal of a polygon (not normalised; its length is twice the polygon's area).
Vec3 PolygonAreaNormal(const SurfaceMesh& mesh, int cell);

// Reverses every polygon (turns inward normals outward).
void FlipOrientation(SurfaceMesh& mesh);

// Euler characteristic V - E + F over the points used by cells.
int EulerCharacteristic(const SurfaceMesh& mesh);

} // namespace polycube
