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

  Vec3 ToGrid(const Vec3& world) const { return (1.0 / spacing) * (world - origin); }
  Vec3 ToWorld(const Vec3& grid) const { return origin + spacing * grid; }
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

// The polycube (world coordinates, as extracted) in grid coordinates: corners and face planes.
Polycube PolycubeInGridCoordinates(const Polycube& world, const GridMapping& grid);

} // namespace polycube
