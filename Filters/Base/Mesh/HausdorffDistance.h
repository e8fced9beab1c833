// The symmetric Hausdorff distance between two triangle surfaces, measured with CGAL's
// Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance: the largest distance from a point of
// either surface to the other, to within a given error bound. Distances a user sets or reads ("how far may
// the shape move", "how far did it move") are this number.
#pragma once

#include "Common/ParameterRange.h"
#include "Mesh/SurfaceMesh.h"

namespace polycube
{

struct HausdorffResult
{
  double estimate = 0.0;   // CGAL's value, a lower bound: the true distance is within errorBound above it
  double errorBound = 0.0;
  // The triangles (of a, of b) where the distance from a to b is realized, and from b to a (-1: unknown).
  int fromA[2] = { -1, -1 };
  int fromB[2] = { -1, -1 };
  double UpperBound() const { return this->estimate + this->errorBound; }
};

// The error bound a measurement uses unless told otherwise, relative to a bounding-box diagonal, and its range.
constexpr double kDefaultRelativeErrorBound = 1e-5;
constexpr ParameterRange kRelativeErrorBoundRange{ 0.0, 0.1, false, true };

// Both surfaces must be triangles (PolycubeSurface gives them); errorBound > 0 in the surfaces' units.
// Throws InputError on an empty or non-triangle surface.
HausdorffResult SymmetricHausdorffDistance(const SurfaceMesh& a, const SurfaceMesh& b, double errorBound);

} // namespace polycube
