#include "Polycube/GridMapping.h"

#include "Common/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace polycube
{

GridMapping MakeGridMapping(const Bounds& bounds, double spacing, int resolution)
{
  const double longest = bounds.LongestSide();
  if (!(longest > 0.0) || !std::isfinite(longest))
  {
    throw InputError("cannot build a grid on a surface with zero or infinite extent");
  }
  GridMapping grid;
  grid.origin = bounds.min;
  if (spacing != 0.0)
  {
    if (!(spacing > 0.0) || !std::isfinite(spacing))
    {
      throw InputError(Message("GridSpacing must be positive (or 0 to use GridResolution); got ", spacing));
    }
    if (longest / spacing > kMaxGridResolution)
    {
      throw InputError(Message("GridSpacing ", spacing, " gives ", longest / spacing,
        " grid cells along the longest side; the limit is ", kMaxGridResolution));
    }
    grid.spacing = spacing;
  }
  else
  {
    CheckParameter("GridResolution", resolution, GridRange::resolution);
    grid.spacing = longest / resolution;
  }
  return grid;
}

double SmallestPlaneGap(const Polycube& pc)
{
  double gap = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    std::vector<double> planes;
    for (const auto& c : pc.corners)
      planes.push_back(c.position[a]);
    std::sort(planes.begin(), planes.end());
    planes.erase(std::unique(planes.begin(), planes.end()), planes.end());
    for (size_t i = 1; i < planes.size(); ++i)
      gap = std::min(gap, planes[i] - planes[i - 1]);
  }
  return gap;
}

int ResolutionHoldingPlanes(const Bounds& bounds, double gap)
{
  const double longest = bounds.LongestSide();
  if (!std::isfinite(gap))
    return 1;
  // The cell is longest / r: r >= longest / gap, with a margin so that the division's rounding cannot
  // leave the gap a hair under one cell.
  const double cells = std::ceil(longest / gap * (1.0 + 1e-12));
  if (!(cells <= kMaxGridResolution))
    throw InputError(Message("two planes of the polycube are ", gap, " apart (", longest / gap,
      " times less than its longest side): no grid of at most ", kMaxGridResolution,
      " cells holds them apart; give GridResolution or GridSpacing explicitly"));
  return std::max(1, static_cast<int>(cells));
}

Polycube PolycubeInGridCoordinates(const Polycube& world, const GridMapping& grid)
{
  // World to grid once per plane (each axis's distinct coordinates), then looked up: every corner of a plane
  // and the face on it get the very same number.
  Polycube onGrid = world;
  for (int a = 0; a < 3; ++a)
  {
    std::vector<double> planes;
    for (const auto& c : world.corners)
      planes.push_back(c.position[a]);
    for (const auto& f : world.faces)
      if (LabelAxis(f.label) == a)
        planes.push_back(f.coordinate);
    std::sort(planes.begin(), planes.end());
    planes.erase(std::unique(planes.begin(), planes.end()), planes.end());
    std::vector<double> mapped(planes.size());
    for (size_t i = 0; i < planes.size(); ++i)
      mapped[i] = grid.ToGrid(a, planes[i]);
    auto map = [&](double v) { return mapped[std::lower_bound(planes.begin(), planes.end(), v) - planes.begin()]; };
    for (auto& c : onGrid.corners)
      c.position[a] = map(c.position[a]);
    for (auto& f : onGrid.faces)
      if (LabelAxis(f.label) == a)
        f.coordinate = map(f.coordinate);
  }
  return onGrid;
}

} // namespace polycube
