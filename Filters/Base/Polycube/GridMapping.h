// The map between world coordinates and the integer grid the optimisation works on:
// grid = (world - origin) / spacing. Kept with every output so results can be put back in world units.
#pragma once

#include "Common/ParameterRange.h"
#include "Polycube/Polycube.h"
#include "Mesh/SurfaceMesh.h"
#include "Common/Vec3.h"

namespace polycube
{

struct GridMapping
{
  Vec3 origin{ 0, 0, 0 };
  double spacing = 1.0;

  // One formula per direction, so one world value always maps to one grid value and back.
  double ToGrid(int axis, double world) const { return (1.0 / spacing) * (world - origin[axis]); }
  double ToWorld(int axis, double grid) const { return origin[axis] + spacing * grid; }
  Vec3 ToGrid(const Vec3& world) const { return { ToGrid(0, world[0]), ToGrid(1, world[1]), ToGrid(2, world[2]) }; }
  Vec3 ToWorld(const Vec3& grid) const { return { ToWorld(0, grid[0]), ToWorld(1, grid[1]), ToWorld(2, grid[2]) }; }
};

// The largest GridResolution accepted: beyond it the integer model has no practical meaning
// (coordinates past 2^20 per axis would also cost the solver precision).
constexpr int kMaxGridResolution = 1 << 20;

// The grid a polycube is optimised on, as a user sets it: GridSpacing world units per cell, or (spacing 0)
// GridResolution cells along the longest bounding-box side.
struct GridOptions
{
  double spacing = 0.0;
  int resolution = 32;
};
namespace GridRange
{
constexpr ParameterRange spacing{ 0.0, std::numeric_limits<double>::infinity() };
constexpr ParameterRange resolution{ 1, kMaxGridResolution };
}

// spacing > 0 is used as is; spacing == 0 derives it from `resolution` cells along the longest side of the
// bounds. The origin is the bounds' minimum corner. Throws InputError on negative, NaN or absurd values.
GridMapping MakeGridMapping(const Bounds& bounds, double spacing, int resolution);

// The smallest distance between two distinct corner coordinates along one axis (the polycube's closest two
// planes), in the polycube's units; infinity when every axis has a single coordinate.
double SmallestPlaneGap(const Polycube& polycube);

// The smallest GridResolution whose cells are at most `gap` wide along the longest side of `bounds`: on
// such a grid every two distinct planes are at least a cell apart, so rounding keeps them apart and in
// order. Throws InputError, naming the gap, past kMaxGridResolution.
int ResolutionHoldingPlanes(const Bounds& bounds, double gap);

// The polycube (world coordinates, as extracted) in grid coordinates: corners and face planes.
Polycube PolycubeInGridCoordinates(const Polycube& world, const GridMapping& grid);

} // namespace polycube
