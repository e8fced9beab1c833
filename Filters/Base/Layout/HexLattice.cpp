#include "Layout/HexLattice.h"

#include "Common/Error.h"
#include "Layout/QuadMesh.h"
#include "Polycube/FaceRows.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace polycube
{

namespace
{
double CellsOf(const PolycubeLattice& lattice)
{
  return static_cast<double>(lattice.size[0]) * static_cast<double>(lattice.size[1]) *
    static_cast<double>(lattice.size[2]);
}
} // namespace

double CellSizeForResolution(const Polycube& pc, int resolution)
{
  CheckParameter("Resolution", resolution, HexLatticeRange::resolution);
  if (resolution == 0 || pc.corners.empty())
    return 1.0;
  double longest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    double low = INFINITY, high = -INFINITY;
    for (const auto& c : pc.corners)
    {
      low = std::min(low, c.position[a]);
      high = std::max(high, c.position[a]);
    }
    longest = std::max(longest, high - low);
  }
  return longest > 0 ? longest / resolution : 1.0;
}

double HexLatticeCells(const Polycube& pc, GridMode mode, double cellSize)
{
  return CellsOf(MakeLattice(pc, mode, cellSize));
}

HexLattice BuildHexLattice(const Polycube& pc, GridMode mode, double cellSize)
{
  HexLattice mesh;
  mesh.lattice = MakeLattice(pc, mode, cellSize);
  const auto& size = mesh.lattice.size;
  const double cells = CellsOf(mesh.lattice);
  if (cells > static_cast<double>(kMaxHexLatticeCells))
    throw InputError(Message("the hex grid would have ", cells, " lattice cells (", size[0], " x ", size[1], " x ",
      size[2], "); at most ", kMaxHexLatticeCells, " are supported: use a coarser grid or GridMode CornerPlanes, "
      "which has the same blocks"));
  const int64_t nx = size[0], ny = size[1], nz = size[2];
  // Per plane x = i and column (j, k): +1 where a -x face enters the solid, -1 where a +x face leaves it.
  std::vector<int8_t> crossing(static_cast<size_t>((nx + 1) * ny * nz), 0);
  auto at = [&](int64_t i, int64_t j, int64_t k) -> int8_t& {
    return crossing[static_cast<size_t>(i + (nx + 1) * (j + ny * k))];
  };
  for (size_t f = 0; f < pc.faces.size(); ++f)
  {
    const PolycubeFace& face = pc.faces[f];
    if (LabelAxis(face.label) != 0)
      continue;
    const int64_t i = mesh.lattice.corner[face.loops[0][0]][0];
    const int8_t sign = LabelSign(face.label) < 0 ? 1 : -1;
    // The face's cells, row by row in z.
    ForEachFaceRow(pc, static_cast<int>(f), mesh.lattice.corner, 1, 2, [&](int64_t k, int64_t y0, int64_t y1) {
      for (int64_t j = y0; j < y1; ++j)
        at(i, j, k) = static_cast<int8_t>(at(i, j, k) + sign);
    });
  }
  mesh.solid.assign(static_cast<size_t>(nx * ny * nz), 0);
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
    {
      int inside = 0;
      for (int64_t i = 0; i <= nx; ++i)
      {
        inside += at(i, j, k);
        if (inside < 0 || inside > 1 || (i == nx && inside != 0))
        {
          const Vec3 p = mesh.lattice.Point(i, j, k);
          throw InputError(Message("the polycube's x faces do not bound a solid along the line y = ", p[1],
            ", z = ", p[2], " (at x = ", p[0], "): an invalid polycube (open, overlapping or wrongly oriented faces)"));
        }
        if (i < nx && inside)
        {
          mesh.solid[mesh.Index(i, j, k)] = 1;
          ++mesh.numberOfHexahedra;
        }
      }
    }
  return mesh;
}

HexahedralMesh Hexahedra(const HexLattice& mesh, const std::vector<int32_t>* blockOfCell)
{
  const auto& n = mesh.lattice.size;
  HexahedralMesh out;
  out.hexahedra.reserve(static_cast<size_t>(mesh.numberOfHexahedra));
  out.references.reserve(static_cast<size_t>(mesh.numberOfHexahedra));
  std::vector<int32_t> pointId(static_cast<size_t>((n[0] + 1) * (n[1] + 1) * (n[2] + 1)), -1);
  auto point = [&](int64_t i, int64_t j, int64_t k) {
    int32_t& id = pointId[static_cast<size_t>(i + (n[0] + 1) * (j + (n[1] + 1) * k))];
    if (id < 0)
    {
      id = static_cast<int32_t>(out.points.size());
      out.points.push_back(mesh.lattice.Point(i, j, k));
    }
    return static_cast<int>(id);
  };
  mesh.ForEachSolidCell([&](int64_t i, int64_t j, int64_t k, size_t c) {
    out.hexahedra.push_back({ point(i, j, k), point(i + 1, j, k), point(i + 1, j + 1, k), point(i, j + 1, k),
      point(i, j, k + 1), point(i + 1, j, k + 1), point(i + 1, j + 1, k + 1), point(i, j + 1, k + 1) });
    out.references.push_back(blockOfCell ? (*blockOfCell)[c] + 1 : 1);
  });
  return out;
}

std::vector<int> HexPointFaces(const Polycube& pc, const HexLattice& mesh, const HexahedralMesh& hexahedra)
{
  // Both meshes take their points from the lattice (PolycubeLattice::Point): equal positions, bit for bit.
  const QuadMesh quads = BuildQuadMesh(pc, mesh.lattice);
  std::map<Vec3, int> faceAt;
  for (size_t q = 0; q < quads.quads.size(); ++q)
    for (int p : quads.quads[q])
      faceAt.emplace(quads.points[p], quads.quadFace[q]);
  std::vector<int> faces(hexahedra.points.size(), -1);
  for (size_t p = 0; p < hexahedra.points.size(); ++p)
  {
    const auto it = faceAt.find(hexahedra.points[p]);
    if (it != faceAt.end())
      faces[p] = it->second;
  }
  return faces;
}

} // namespace polycube
