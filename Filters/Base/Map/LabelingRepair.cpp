#include "Map/LabelingRepair.h"

#include "Common/Error.h"

#include <algorithm>

namespace polycube
{

namespace
{
std::vector<LabelingDefect> Blocking(const SurfaceMesh& mesh, const Charts& charts)
{
  std::vector<LabelingDefect> defects = CheckCharts(mesh, charts);
  defects.erase(std::remove_if(defects.begin(), defects.end(),
                  [](const LabelingDefect& d) { return d.kind == LabelingDefectKind::TurningBoundary; }),
    defects.end());
  return defects;
}

// The chart a defect blames: the one whose label goes.
int ChartAtFault(const LabelingDefect& defect, const std::vector<int>& size,
  const std::vector<std::vector<int>>& chartsAtVertex)
{
  switch (defect.kind)
  {
    case LabelingDefectKind::OppositeNeighbours:
      return size[defect.other] < size[defect.chart] ? defect.other : defect.chart;
    case LabelingDefectKind::BadCorner:
    {
      const auto& at = chartsAtVertex[defect.vertex];
      return *std::min_element(at.begin(), at.end(), [&](int a, int b) { return size[a] < size[b]; });
    }
    default:
      return defect.chart;
  }
}
} // namespace

bool ForbidChartLabel(const Charts& charts, int chart, ForbiddenLabels& forbidden)
{
  bool left = true;
  for (size_t t = 0; t < charts.chartOf.size(); ++t)
    if (charts.chartOf[t] == chart)
    {
      forbidden[t][charts.label[chart]] = true;
      left = left && !std::all_of(forbidden[t].begin(), forbidden[t].end(), [](bool f) { return f; });
    }
  return left;
}

RepairedLabeling RepairLabeling(const SurfaceMesh& mesh, const EdgeAdjacency& adjacency,
  const LabelingOptions& options, const ChartLabeling& start, int maxRounds)
{
  RepairedLabeling result;
  result.labeling = start;
  ForbiddenLabels forbidden(mesh.polygons.size());
  for (auto& f : forbidden)
    f.fill(false);
  for (int round = 1;; ++round)
  {
    result.charts = ComputeCharts(mesh, adjacency, result.labeling.label);
    result.remaining = Blocking(mesh, result.charts);
    if (result.remaining.empty() || round > maxRounds)
      return result;
    const Charts& charts = result.charts;
    std::vector<int> size(charts.label.size(), 0);
    for (int c : charts.chartOf)
      ++size[c];
    const std::vector<std::vector<int>> chartsAtVertex = ChartsAtPoints(mesh, charts.chartOf);
    std::vector<char> blamed(charts.label.size(), 0);
    for (const LabelingDefect& defect : result.remaining)
    {
      const int chart = ChartAtFault(defect, size, chartsAtVertex);
      if (blamed[chart])
        continue;
      blamed[chart] = 1;
      result.repairs.push_back({ round, chart, charts.label[chart], size[chart], defect.what });
    }
    bool exhausted = false;
    for (int c = 0; c < static_cast<int>(charts.label.size()); ++c)
      if (blamed[c])
        exhausted = !ForbidChartLabel(charts, c, forbidden) || exhausted;
    if (exhausted)
      return result; // some triangle has no label left: what remains cannot be repaired this way
    result.labeling = LabelCharts(mesh, adjacency, options, &forbidden);
  }
}

} // namespace polycube
