// Small hex meshes for the volume tests: a block of unit cubes, and its boundary quads as a surface.
#pragma once

#include "Mesh/HexahedralMesh.h"
#include "Mesh/SurfaceMesh.h"
#include "Volume/HexPadding.h"

#include <vector>

namespace polycube
{
namespace testing
{

// An nx x ny x nz block of unit cubes, references 1 + (the cube's x half: 0 or 1).
inline HexahedralMesh BoxHexMesh(int nx, int ny, int nz)
{
  HexahedralMesh mesh;
  auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        mesh.points.push_back({ double(i), double(j), double(k) });
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        mesh.hexahedra.push_back({ id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) });
        mesh.references.push_back(1 + (2 * i >= nx));
      }
  return mesh;
}

// The boundary quads as a surface (the model's for volume checks).
inline SurfaceMesh BoundarySurface(const HexahedralMesh& mesh, const std::vector<Vec3>& at)
{
  SurfaceMesh s;
  s.points = at;
  for (const auto& q : BoundaryQuads(mesh))
    s.polygons.push_back({ q.points[0], q.points[1], q.points[2], q.points[3] });
  return s;
}

} // namespace testing
} // namespace polycube
