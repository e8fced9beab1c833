#include "Layout/Lattice.h"

#include "Common/Error.h"
#include "Polycube/PlaneRanks.h"

#include <cmath>

namespace polycube
{

namespace
{

// Grid points are packed in 21 bits per axis by the meshes built on a lattice.
constexpr int64_t kMaxGridIndex = (int64_t(1) << 21) - 1;

void CheckSize(int axis, int64_t cells)
{
  if (cells > kMaxGridIndex)
    throw InputError(Message("the polycube spans ", cells, " grid cells along ", AxisName(axis), "; at most ",
      kMaxGridIndex, " are supported"));
}

// UnitGrid: integer corner coordinates, indices from the smallest.
PolycubeLattice UnitLattice(const Polycube& pc)
{
  PolycubeLattice lattice;
  lattice.corner.resize(pc.corners.size());
  std::array<int64_t, 3> low{ INT64_MAX, INT64_MAX, INT64_MAX }, high{ INT64_MIN, INT64_MIN, INT64_MIN };
  for (size_t i = 0; i < pc.corners.size(); ++i)
    for (int a = 0; a < 3; ++a)
    {
      const double v = pc.corners[i].position[a];
      if (!std::isfinite(v) || v != std::round(v) || std::abs(v) > 1e15)
        throw InputError(Message("corner ", i, " has the non-integer grid coordinate ", AxisName(a), " = ", v,
          ": the unit grid needs an integer polycube (run AlignmentSolve's Thesis method first, or use "
          "GridMode Graded or CornerPlanes)"));
      lattice.corner[i][a] = static_cast<int64_t>(v);
      low[a] = std::min(low[a], lattice.corner[i][a]);
      high[a] = std::max(high[a], lattice.corner[i][a]);
    }
  for (int a = 0; a < 3; ++a)
  {
    lattice.size[a] = high[a] - low[a];
    CheckSize(a, lattice.size[a]);
    lattice.lines[a].resize(static_cast<size_t>(lattice.size[a]) + 1);
    for (int64_t i = 0; i <= lattice.size[a]; ++i)
      lattice.lines[a][static_cast<size_t>(i)] = static_cast<double>(low[a] + i);
  }
  for (auto& c : lattice.corner)
    for (int a = 0; a < 3; ++a)
      c[a] -= low[a];
  return lattice;
}

} // namespace

PolycubeLattice MakeLattice(const Polycube& pc, GridMode mode, double cellSize)
{
  if (pc.corners.empty() || pc.faces.empty())
    throw InputError("the polycube has no corners or faces");
  if (!(cellSize > 0) || !std::isfinite(cellSize))
    throw InputError(Message("the largest lattice cell must be a positive size, not ", cellSize));
  if (mode == GridMode::UnitGrid)
    return UnitLattice(pc);
  // CornerPlanes: one cell per interval between neighbouring planes; Graded: an interval of length L gets
  // ceil(L / cellSize) equal cells (so, cellSize 1, an integer interval of n units gets n cells).
  const PlaneRanks ranks = RankPlanes(pc); // also checks that the loops are planar and axis-aligned
  PolycubeLattice lattice;
  std::vector<int64_t> planeLine[3]; // per axis: the grid line of each plane
  for (int a = 0; a < 3; ++a)
  {
    const auto& p = ranks.planes[a];
    planeLine[a].assign(p.size(), 0);
    for (size_t r = 1; r < p.size(); ++r)
    {
      const double cells = mode == GridMode::Graded ? std::ceil((p[r] - p[r - 1]) / cellSize) : 1.0;
      if (!(cells <= static_cast<double>(kMaxGridIndex)))
        CheckSize(a, kMaxGridIndex + 1);
      planeLine[a][r] = planeLine[a][r - 1] + std::max<int64_t>(1, static_cast<int64_t>(cells));
      CheckSize(a, planeLine[a][r]);
    }
    lattice.size[a] = planeLine[a].back();
    lattice.lines[a].resize(static_cast<size_t>(lattice.size[a]) + 1);
    for (size_t r = 0; r < p.size(); ++r)
    {
      lattice.lines[a][static_cast<size_t>(planeLine[a][r])] = p[r]; // the plane itself, exactly
      if (r + 1 == p.size())
        break;
      const int64_t n = planeLine[a][r + 1] - planeLine[a][r];
      for (int64_t t = 1; t < n; ++t)
        lattice.lines[a][static_cast<size_t>(planeLine[a][r] + t)] =
          p[r] + static_cast<double>(t) * (p[r + 1] - p[r]) / static_cast<double>(n);
    }
  }
  lattice.corner.resize(pc.corners.size());
  for (size_t i = 0; i < pc.corners.size(); ++i)
    for (int a = 0; a < 3; ++a)
      lattice.corner[i][a] = planeLine[a][static_cast<size_t>(ranks.corner[i][a])];
  return lattice;
}

} // namespace polycube
