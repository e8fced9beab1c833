// Small synthetic surfaces for the core tests.
#pragma once

#include "Polycube/GridMapping.h"
#include "Polycube/PolycubeExtraction.h"
#include "Mesh/SurfaceIO.h"
#include "Mesh/SurfaceMesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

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

// The polycube of a surface with its corners on the grid (spacing > 0, or `resolution` cells along the
// longest side), as the filters see it; coordinates within 1e-6 of an integer (world-unit rounding noise,
// e.g. 2.5 * 3) are made integers, face planes follow their first corner.
inline Polycube PolycubeOnGrid(const SurfaceMesh& mesh, double spacing, int resolution = 0)
{
  const ExtractionResult r = ExtractPolycube(mesh, ExtractionOptions());
  const GridMapping grid = MakeGridMapping(ComputeBounds(r.surface.points), spacing, resolution);
  Polycube pc = PolycubeInGridCoordinates(r.polycube, grid);
  for (auto& c : pc.corners)
  {
    for (double& v : c.position)
      if (std::abs(v - std::round(v)) < 1e-6)
        v = std::round(v);
  }
  for (auto& f : pc.faces)
    f.coordinate = pc.corners[f.loops[0][0]].position[LabelAxis(f.label)];
  return pc;
}

// Calls visit(file name, path) for every Data/*.obj in name order, each under a SCOPED_TRACE of its name;
// returns how many.
template <typename Visit>
int ForEachDataFile(Visit visit)
{
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(POLYCUBE_DATA_DIR))
    if (entry.path().extension() == ".obj")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files)
  {
    SCOPED_TRACE(file.filename().string());
    visit(file.filename().string(), file.string());
  }
  return static_cast<int>(files.size());
}

// A Data/ file's polycube on the grid.
inline Polycube DataPolycubeOnGrid(const std::string& name, double spacing, int resolution = 0)
{
  return PolycubeOnGrid(ReadOBJ(std::string(POLYCUBE_DATA_DIR) + "/" + name), spacing, resolution);
}

} // namespace testing
} // namespace polycube
