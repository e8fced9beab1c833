// Small synthetic surfaces for the core tests.
#pragma once

#include "SurfaceMesh.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace polycube
{
namespace testing
{

// A prism: the x-z profile (a simple polygon, either orientation) extruded over y in [0, depth]; the two
// caps are single polygons, the sides quads. Outward oriented.
inline SurfaceMesh PrismFromProfile(std::vector<std::pair<double, double>> profile, double depth)
{
  double area = 0;
  for (size_t i = 0; i < profile.size(); ++i)
  {
    const auto& a = profile[i];
    const auto& b = profile[(i + 1) % profile.size()];
    area += a.first * b.second - b.first * a.second;
  }
  if (area < 0)
    std::reverse(profile.begin(), profile.end()); // counter-clockwise in (x, z): the y = 0 cap faces -y
  SurfaceMesh m;
  const int n = static_cast<int>(profile.size());
  for (double y : { 0.0, depth })
    for (const auto& p : profile)
      m.points.push_back({ p.first, y, p.second });
  std::vector<int> front, back;
  for (int i = 0; i < n; ++i)
  {
    front.push_back(i);
    back.push_back(2 * n - 1 - i);
  }
  m.polygons.push_back(front);
  m.polygons.push_back(back);
  for (int i = 0; i < n; ++i)
  {
    const int j = (i + 1) % n;
    m.polygons.push_back({ i, n + i, n + j, j });
  }
  return m;
}

inline SurfaceMesh UnitCube()
{
  return PrismFromProfile({ { 0, 0 }, { 0, 1 }, { 1, 1 }, { 1, 0 } }, 1.0);
}

} // namespace testing
} // namespace polycube
