// The polycube a labeling asks for (issue 25, "deformation", first version): per axis, every triangle of a
// chart of that axis (label +A or -A) puts its three vertices on one plane — one unknown per plane, the
// vertices merged by union-find, so they share the value bit for bit — and every other vertex follows the
// mesh's own edge vectors in least squares (Eigen's sparse Cholesky):
//   min over x_A of  sum_edges (x_i - x_j - (p_i - p_j)_A)^2 + eps sum_i (x_i - p_i,A)^2,
// eps = kAnchorWeight only fixing the translation. A triangle whose three vertices would all share a plane of
// a second axis too (all on one chart boundary: a line in the polycube) is split at its centroid first, which
// does not move the surface. What it does not do yet (the next step): keep planes that must stay apart apart
// and untangle flipped triangles; `flipped` counts them, and the result is a polycube only when it is 0.
#pragma once

#include "Mesh/SurfaceMesh.h"

#include <vector>

namespace polycube
{

constexpr double kAnchorWeight = 1e-6;

struct PolycubeDeformation
{
  SurfaceMesh model;           // the input after the splits (the same surface), points in the input's order
                               //   then the added centroids
  std::vector<int> label;      // per triangle of `model`
  SurfaceMesh polycube;        // the same points and triangles, deformed
  int splitTriangles = 0;      // triangles split at their centroid (each became three)
  int flipped = 0;             // triangles of `polycube` not facing their label's direction (or degenerate)
};

// `triangles`: a closed triangle mesh; `labels`: one chart label (0..5) per triangle. Throws InputError on
// sizes that disagree or a label out of range.
PolycubeDeformation DeformToPolycube(const SurfaceMesh& triangles, const std::vector<int>& labels);

// Triangles of `polycube` whose orientation in the plane of their label's axis disagrees with the label's
// sign (or that have no area there), ascending.
std::vector<int> FlippedTriangles(const SurfaceMesh& polycube, const std::vector<int>& labels);

} // namespace polycube
