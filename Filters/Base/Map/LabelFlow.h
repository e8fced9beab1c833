// A guide for the polycube deformation: the mesh turned, step by step, towards the polycube its labels ask
// for. As-rigid-as-possible iterations (Sorkine and Alexa 2007) whose local step takes each triangle's
// best-fit rotation and then turns its normal on to its label's direction (the rotation-driven idea of
// Gregson et al. 2011, "All-hex mesh generation via volumetric polycube deformation"); the global step solves
// the cotangent Laplacian, factored once. The result is near the polycube in shape (planes, boundary lengths,
// the charts' outlines), so placing the planes and embedding the charts from it folds less than from the mesh.
#pragma once

#include "Mesh/SurfaceMesh.h"

#include <vector>

namespace polycube
{

struct LabelFlow
{
  std::vector<Vec3> points;  // the guide: the mesh's points moved, same order
  int iterations = 0;        // iterations run
  double meanAngle = 0.0;    // area-weighted mean angle (degrees) between a triangle's normal and its label's
                             //   direction at the end
};

// `labels` per triangle (0..5). Stops after `iterations` or when the mean angle is below `stopAngle` degrees.
LabelFlow FlowTowardsLabels(const SurfaceMesh& mesh, const std::vector<int>& labels, int iterations,
  double stopAngle = 1.0);

} // namespace polycube
