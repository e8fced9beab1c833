// The polycube map of an ordinary closed triangle mesh (issue 25), as one call: the mesh checked, labelled
// by the graph cut (ChartLabeling.h), its labeling repaired (LabelingRepair.h), deformed (PolycubeDeformation.h
// and Untangle.h), and its distortion measured. The polycube has the model's points and triangles (the model
// being the input after the splits the map needed), so a layout on the polycube carries to the model as is.
//
// Distortion, per triangle, of the linear map J from its model triangle to its polycube triangle (in their
// planes), with singular values s1 >= s2 and g = (polycube area) / (model area) over the whole surface:
//   area distortion  d_A = max(r, 1 / r),  r = s1 s2 / g  (1: the triangle keeps its share of the area);
//   angle distortion d_C = s1 / s2                          (1: conformal, angles kept).
// Each is reported as its model-area-weighted mean and its maximum.
#pragma once

#include "Map/ChartLabeling.h"
#include "Map/LabelingRepair.h"
#include "Mesh/SurfaceMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

struct PolycubeMapOptions
{
  LabelingOptions labeling;
  int repairRounds = kDefaultRepairRounds;
  // When the labeling at labeling.compactness gives no map, try it at the ladder's other values too.
  bool searchCompactness = true;
};
// The factors of the user's Compactness tried in turn when it gives no map (searchCompactness): halving it
// mapped airplane1 and bottle1 of polycube-eval, four times it buste (BENCHMARKS.md, "Polycube map").
constexpr double kCompactnessLadder[] = { 0.5, 4.0, 0.25, 2.0 };
// A mesh of fewer triangles that does not map is split (each triangle in four) and mapped again: CGAL's
// polygonal double torus (460 triangles) maps once split.
constexpr int kRefineBelowTriangles = 4000;
namespace PolycubeMapRange
{
constexpr ParameterRange repairRounds{ 0, 1000 };
}

struct MapDistortion
{
  double areaMean = 1.0, areaMax = 1.0, angleMean = 1.0, angleMax = 1.0;
};

// Iterations of the label flow at most (it stops earlier once the normals are within a degree of their axes).
constexpr int kLabelFlowIterations = 30;

struct PolycubeMapResult
{
  SurfaceMesh model;        // the input, outward oriented, after the splits (same surface)
  SurfaceMesh polycube;     // the same points and triangles on the polycube
  std::vector<int> label;   // per triangle: 0..5 (+X, -X, +Y, -Y, +Z, -Z)
  std::vector<int> chart;   // per triangle: its chart
  int charts = 0, corners = 0;
  std::vector<std::string> repairs; // one sentence per repair (and per fix of the input: merged points,
                                    // reoriented surface)
  int splitEdges = 0;
  int flipped = 0;          // always 0 in a result (a map with flips is an error)
  bool guided = false;      // deformed from the label flow's guide (FlowTowardsLabels), not the mesh
  int flowIterations = 0;   // the label flow's iterations, when it ran
  double compactness = 0.0; // the Compactness of the labeling that mapped (the options' unless searched)
  MapDistortion distortion;
};

// Polygons are split into triangles first (TriangulatePolygons). Throws InputError, naming what and where,
// when the input is not one closed, manifold piece (NaN coordinates, open edges, non-manifold points, several
// pieces, a polygon folded in its plane), when no labeling can be repaired (the first chart or corner at
// fault at the user's Compactness) or when every deformation leaves a triangle flipped.
PolycubeMapResult MapToPolycube(const SurfaceMesh& triangles, const PolycubeMapOptions& options,
  const std::function<void(double, const std::string&)>& progress = nullptr);

// The distortion of a map between two meshes of the same triangles.
MapDistortion MeasureDistortion(const SurfaceMesh& model, const SurfaceMesh& polycube);

} // namespace polycube
