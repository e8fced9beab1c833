// The charts of a labeling and the local rules a polycube asks of them (issue 25, "validity"): the charts are
// the edge-connected triangles of one label; a corner is a vertex where three or more charts meet; a chart's
// boundary is cut at its corners into segments (one per neighbouring chart run). A labeling can be a
// polycube's only when
//   - no two charts of opposite labels (+X and -X) share a boundary edge;
//   - every chart has at least four boundary segments (a face of a polycube is at least a quadrilateral);
//   - every corner joins exactly three charts, of three different axes;
//   - every boundary segment between charts of axes a and b is monotone along the third axis (no turning
//     point: the polycube edge it becomes is straight along that axis).
// Local rules miss global contradictions; the deformation is the final check.
#pragma once

#include "Map/ChartLabeling.h"
#include "Mesh/SurfaceMesh.h"

#include <string>
#include <vector>

namespace polycube
{

struct ChartSegment
{
  int chart = -1, other = -1;  // the charts on its two sides
  std::vector<int> vertices;   // along it, from corner to corner (a closed loop: first == last, no corner)
};

struct Charts
{
  std::vector<int> chartOf;    // per triangle
  std::vector<int> label;      // per chart
  std::vector<int> corners;    // vertices where three or more charts meet, ascending
  std::vector<ChartSegment> segments; // each boundary segment once (chart < other)
  std::vector<int> segmentsOfChart;   // per chart: its boundary segments
};

// Per point of `mesh`, the charts (of `chartOf`, one per triangle) around it, in the order first met.
std::vector<std::vector<int>> ChartsAtPoints(const SurfaceMesh& mesh, const std::vector<int>& chartOf);

// Charts, corners and boundary segments of a labeling of a closed triangle mesh.
Charts ComputeCharts(const SurfaceMesh& triangles, const EdgeAdjacency& adjacency, const std::vector<int>& labels);

enum class LabelingDefectKind : int
{
  OppositeNeighbours = 0, // two charts of opposite labels share a boundary
  TooFewSegments = 1,     // a chart with fewer than four boundary segments
  BadCorner = 2,          // a corner that does not join three charts of three axes
  TurningBoundary = 3     // a boundary segment not monotone along its edge's axis
};
const char* LabelingDefectName(LabelingDefectKind kind);

struct LabelingDefect
{
  LabelingDefectKind kind = LabelingDefectKind::OppositeNeighbours;
  int chart = -1;   // the chart at fault (the first of two)
  int other = -1;   // the second chart, when two are involved
  int vertex = -1;  // the corner or turning point, when one is
  std::string what; // a sentence naming them
};

// Every defect of the rules above, charts in order; empty when the labeling passes them.
std::vector<LabelingDefect> CheckCharts(const SurfaceMesh& triangles, const Charts& charts);

} // namespace polycube
