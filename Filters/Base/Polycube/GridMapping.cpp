#include "Polycube/GridMapping.h"

#include "Common/Error.h"

#include <cmath>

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

Polycube PolycubeInGridCoordinates(const Polycube& world, const GridMapping& grid)
{
  Polycube onGrid = world;
  for (auto& c : onGrid.corners)
    c.position = grid.ToGrid(c.position);
  for (auto& f : onGrid.faces)
    f.coordinate = (f.coordinate - grid.origin[LabelAxis(f.label)]) / grid.spacing;
  return onGrid;
}

} // namespace polycube
