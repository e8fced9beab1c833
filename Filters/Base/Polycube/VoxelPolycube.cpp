#include "Polycube/VoxelPolycube.h"

#include "Common/Error.h"
#include "Common/Random.h"
#include "Common/UnionFind.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

namespace polycube
{

namespace
{

// splitmix64: a tiny deterministic generator whose output does not depend on the standard library.
const int kNeighbors[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };

// Labels 6-connected components of voxels whose filled state equals `value`; returns component sizes.
std::vector<long> LabelComponents(const VoxelGrid& g, uint8_t value, std::vector<int>& label)
{
  const int n0 = g.Size(0), n1 = g.Size(1), n2 = g.Size(2);
  label.assign(g.filled.size(), -1);
  std::vector<long> sizes;
  std::vector<std::array<int, 3>> stack;
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i)
      {
        const size_t idx = g.Index(i, j, k);
        if (g.filled[idx] != value || label[idx] >= 0)
          continue;
        const int id = static_cast<int>(sizes.size());
        sizes.push_back(0);
        label[idx] = id;
        stack.push_back({ i, j, k });
        while (!stack.empty())
        {
          const auto v = stack.back();
          stack.pop_back();
          ++sizes[id];
          for (const auto& d : kNeighbors)
          {
            const int a = v[0] + d[0], b = v[1] + d[1], c = v[2] + d[2];
            if (a < 0 || b < 0 || c < 0 || a >= n0 || b >= n1 || c >= n2)
              continue;
            const size_t nidx = g.Index(a, b, c);
            if (g.filled[nidx] == value && label[nidx] < 0)
            {
              label[nidx] = id;
              stack.push_back({ a, b, c });
            }
          }
        }
      }
  return sizes;
}

// Within a 2x2x2 block (bit i = local voxel (i&1, (i>>1)&1, (i>>2)&1)), is the set `mask` 6-connected?
bool BlockConnected(int mask)
{
  if (mask == 0)
    return true;
  int seen = mask & (-mask);
  while (true)
  {
    int grown = seen;
    for (int v = 0; v < 8; ++v)
      if (seen & (1 << v))
        for (int bit = 1; bit <= 4; bit <<= 1)
          grown |= (1 << (v ^ bit)) & mask;
    if (grown == seen)
      break;
    seen = grown;
  }
  return seen == mask;
}

} // namespace

namespace
{

void CheckMeshToVoxelize(const SurfaceMesh& mesh)
{
  if (mesh.points.empty() || mesh.polygons.empty())
  {
    throw InputError("the mesh to voxelize is empty");
  }
  for (size_t i = 0; i < mesh.points.size(); ++i)
    for (double v : mesh.points[i])
      if (!std::isfinite(v))
        throw InputError(Message("point ", i, " of the mesh to voxelize has a non-finite coordinate"));
  if (!(ComputeBounds(mesh.points).LongestSide() > 0))
  {
    throw InputError("the mesh to voxelize has zero extent");
  }
}

// The voxel whose [lines[k], lines[k+1]) holds v (clamped).
int Slot(const std::vector<double>& lines, double v)
{
  const int k = static_cast<int>(std::upper_bound(lines.begin(), lines.end(), v) - lines.begin()) - 1;
  return std::min(std::max(k, 0), static_cast<int>(lines.size()) - 2);
}

} // namespace

VoxelGrid VoxelizeOnLines(const SurfaceMesh& mesh, const std::vector<double> lines[3])
{
  CheckMeshToVoxelize(mesh);
  VoxelGrid g;
  for (int a = 0; a < 3; ++a)
  {
    g.lines[a] = lines[a];
    if (g.lines[a].size() < 2 || !std::is_sorted(g.lines[a].begin(), g.lines[a].end()) ||
      std::adjacent_find(g.lines[a].begin(), g.lines[a].end()) != g.lines[a].end())
      throw InputError(Message("the voxel lattice along ", AxisName(a), " needs increasing lines"));
  }
  const int n0 = g.Size(0), n1 = g.Size(1), n2 = g.Size(2);
  g.filled.assign(static_cast<size_t>(n0) * n1 * n2, 0);

  // Column (i, j) is the line through the voxel centres, nudged by an irrational fraction of the voxel so it
  // passes through no mesh vertex or edge in practice.
  std::vector<std::vector<double>> crossings(static_cast<size_t>(n0) * n1);
  const double nudgeX = 0.5 + 1e-6 * 0.7071067811865476, nudgeY = 0.5 + 1e-6 * 0.5773502691896258;
  auto columnX = [&](int i) { return g.lines[0][i] + nudgeX * (g.lines[0][i + 1] - g.lines[0][i]); };
  auto columnY = [&](int j) { return g.lines[1][j] + nudgeY * (g.lines[1][j + 1] - g.lines[1][j]); };
  for (const auto& poly : mesh.polygons)
  {
    for (size_t t = 1; t + 1 < poly.size(); ++t)
    {
      const Vec3& p0 = mesh.points[poly[0]];
      const Vec3& p1 = mesh.points[poly[t]];
      const Vec3& p2 = mesh.points[poly[t + 1]];
      const double det = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
      if (det == 0.0)
        continue; // vertical triangle: no column crosses its interior
      const double xmin = std::min({ p0[0], p1[0], p2[0] }), xmax = std::max({ p0[0], p1[0], p2[0] });
      const double ymin = std::min({ p0[1], p1[1], p2[1] }), ymax = std::max({ p0[1], p1[1], p2[1] });
      const int i0 = std::max(0, Slot(g.lines[0], xmin) - 1), i1 = std::min(n0 - 1, Slot(g.lines[0], xmax) + 1);
      const int j0 = std::max(0, Slot(g.lines[1], ymin) - 1), j1 = std::min(n1 - 1, Slot(g.lines[1], ymax) + 1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
        {
          const double x = columnX(i);
          const double y = columnY(j);
          const double u = ((x - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (y - p0[1])) / det;
          const double v = ((p1[0] - p0[0]) * (y - p0[1]) - (x - p0[0]) * (p1[1] - p0[1])) / det;
          if (u < 0 || v < 0 || u + v > 1)
            continue;
          crossings[static_cast<size_t>(i) + static_cast<size_t>(n0) * j].push_back(
            p0[2] + u * (p1[2] - p0[2]) + v * (p2[2] - p0[2]));
        }
    }
  }
  for (int j = 0; j < n1; ++j)
    for (int i = 0; i < n0; ++i)
    {
      auto& zs = crossings[static_cast<size_t>(i) + static_cast<size_t>(n0) * j];
      std::sort(zs.begin(), zs.end());
      size_t below = 0;
      for (int k = 0; k < n2; ++k)
      {
        const double z = 0.5 * (g.lines[2][k] + g.lines[2][k + 1]);
        while (below < zs.size() && zs[below] < z)
          ++below;
        g.filled[g.Index(i, j, k)] = (below % 2 == 1) ? 1 : 0;
      }
    }
  return g;
}

VoxelGrid VoxelizeSurface(const SurfaceMesh& mesh, int resolution)
{
  CheckParameter("voxel Resolution", resolution, VoxelRange::resolution);
  CheckMeshToVoxelize(mesh);
  const Bounds b = ComputeBounds(mesh.points);
  const double cell = b.LongestSide() / resolution;
  std::vector<double> lines[3];
  for (int a = 0; a < 3; ++a)
  {
    const double extent = b.max[a] - b.min[a];
    const int n = std::max(1, static_cast<int>(std::ceil(extent / cell - 1e-9)));
    // Centred on the mesh, with one empty layer of padding on each side.
    const double origin = b.min[a] - 0.5 * (n * cell - extent) - cell;
    for (int i = 0; i <= n + 2; ++i)
      lines[a].push_back(origin + i * cell);
  }
  return VoxelizeOnLines(mesh, lines);
}

std::array<std::vector<double>, 3> QuantileLattice(const SurfaceMesh& mesh, int resolution)
{
  CheckParameter("voxel Resolution", resolution, VoxelRange::resolution);
  CheckMeshToVoxelize(mesh);
  std::array<std::vector<double>, 3> lines;
  for (int a = 0; a < 3; ++a)
  {
    std::vector<double> values;
    for (const Vec3& p : mesh.points)
      values.push_back(p[a]);
    std::sort(values.begin(), values.end());
    auto& l = lines[a];
    for (int i = 0; i <= resolution; ++i)
      l.push_back(values[static_cast<size_t>(std::llround(static_cast<double>(i) / resolution * (values.size() - 1)))]);
    l.erase(std::unique(l.begin(), l.end()), l.end());
    if (l.size() < 2)
      throw InputError(Message("the mesh is flat along ", AxisName(a), ": no lattice"));
    // One empty layer of padding on each side.
    l.insert(l.begin(), l.front() - (l[1] - l[0]));
    l.push_back(l.back() + (l.back() - l[l.size() - 2]));
  }
  return lines;
}

void RepairVoxels(VoxelGrid& g, VoxelReport* report)
{
  VoxelReport local;
  VoxelReport& rep = report ? *report : local;
  std::vector<int> label;
  const int n0 = g.Size(0), n1 = g.Size(1), n2 = g.Size(2);

  // Largest solid piece (the first one found wins a tie, so the result is deterministic).
  std::vector<long> sizes = LabelComponents(g, 1, label);
  if (sizes.empty())
  {
    throw InputError("no voxel centre is inside the mesh: raise the voxel Resolution or check the mesh is closed");
  }
  const int keep = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (size_t i = 0; i < g.filled.size(); ++i)
  {
    if (g.filled[i] && label[i] != keep)
    {
      g.filled[i] = 0;
      ++rep.droppedComponentVoxels;
    }
  }

  bool changed = true;
  while (changed)
  {
    changed = false;
    // Cavities: empty voxels not connected to the (padded, hence empty) grid corner are made solid.
    LabelComponents(g, 0, label);
    const int outside = label[g.Index(0, 0, 0)];
    for (size_t i = 0; i < g.filled.size(); ++i)
    {
      if (!g.filled[i] && label[i] != outside)
      {
        g.filled[i] = 1;
        ++rep.filledCavityVoxels;
        changed = true;
      }
    }
    // Non-manifold edges and vertices: in each 2x2x2 block both parts must be 6-connected. Add the empty
    // voxel of a bad block that touches the most solid ones, then look again.
    for (int k = 0; k + 1 < n2; ++k)
      for (int j = 0; j + 1 < n1; ++j)
        for (int i = 0; i + 1 < n0; ++i)
        {
          int mask = 0;
          for (int v = 0; v < 8; ++v)
            if (g.Filled(i + (v & 1), j + ((v >> 1) & 1), k + ((v >> 2) & 1)))
              mask |= 1 << v;
          if (BlockConnected(mask) && BlockConnected(~mask & 0xff))
            continue;
          int best = -1, bestTouch = -1;
          for (int v = 0; v < 8; ++v)
          {
            if (mask & (1 << v))
              continue;
            int touch = 0;
            for (int bit = 1; bit <= 4; bit <<= 1)
              touch += (mask >> (v ^ bit)) & 1;
            if (touch > bestTouch)
            {
              best = v;
              bestTouch = touch;
            }
          }
          g.filled[g.Index(i + (best & 1), j + ((best >> 1) & 1), k + ((best >> 2) & 1))] = 1;
          ++rep.repairVoxels;
          changed = true;
        }
  }
  for (int a = 0; a < 3; ++a)
    rep.gridSize[a] = g.Size(a);
  rep.solidVoxels = std::count(g.filled.begin(), g.filled.end(), 1);
}

SurfaceMesh VoxelBoundary(const VoxelGrid& g, bool triangulate)
{
  SurfaceMesh mesh;
  const int n0 = g.Size(0), n1 = g.Size(1), n2 = g.Size(2);
  std::map<std::array<int, 3>, int> pointId;
  auto point = [&](int i, int j, int k) {
    auto it = pointId.find({ i, j, k });
    if (it != pointId.end())
      return it->second;
    const int id = static_cast<int>(mesh.points.size());
    pointId[{ i, j, k }] = id;
    mesh.points.push_back({ g.lines[0][i], g.lines[1][j], g.lines[2][k] });
    return id;
  };
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i)
      {
        if (!g.Filled(i, j, k))
          continue;
        for (int d = 0; d < 6; ++d)
        {
          const int* o = kNeighbors[d];
          if (g.Filled(i + o[0], j + o[1], k + o[2]))
            continue;
          const int axis = d / 2, u = (axis + 1) % 3, w = (axis + 2) % 3;
          const int positive = (d % 2 == 0);
          // Square corners (u0,w0) (u1,w0) (u1,w1) (u0,w1): counter-clockwise seen from +axis.
          std::array<int, 3> base{ i, j, k };
          if (positive)
            base[axis] += 1;
          std::array<int, 4> ids;
          const int du[4] = { 0, 1, 1, 0 }, dw[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> q = base;
            q[u] += du[c];
            q[w] += dw[c];
            ids[c] = point(q[0], q[1], q[2]);
          }
          if (!positive)
            std::reverse(ids.begin(), ids.end());
          if (triangulate)
          {
            mesh.polygons.push_back({ ids[0], ids[1], ids[2] });
            mesh.polygons.push_back({ ids[0], ids[2], ids[3] });
          }
          else
          {
            mesh.polygons.push_back({ ids[0], ids[1], ids[2], ids[3] });
          }
        }
      }
  return mesh;
}

int JitterFacePlanes(SurfaceMesh& surface, double maxOffset, uint64_t seed)
{
  if (!(maxOffset >= 0.0) || !std::isfinite(maxOffset))
  {
    throw InputError(Message("the plane offset must be a finite value >= 0; got ", maxOffset));
  }
  return JitterFacePlanes(surface, [maxOffset](int, double) { return maxOffset; }, seed);
}

int JitterFacePlanes(SurfaceMesh& surface, const std::function<double(int axis, double plane)>& maxOffset, uint64_t seed)
{
  const size_t nCells = surface.polygons.size();
  // Per cell: axis and the grid plane it lies on (exact coordinate, since the surface is from voxels).
  std::vector<int> axisOf(nCells);
  std::vector<double> planeOf(nCells);
  for (size_t c = 0; c < nCells; ++c)
  {
    const Vec3 n = PolygonAreaNormal(surface, static_cast<int>(c));
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(n[a]) > std::abs(n[axis]))
        axis = a;
    axisOf[c] = axis;
    planeOf[c] = surface.points[surface.polygons[c][0]][axis];
  }
  // Union the cells of one axis and plane that share a point: one group moves as one plane.
  UnionFind planes(nCells);
  std::vector<std::vector<int>> cellsOfPoint(surface.points.size());
  for (size_t c = 0; c < nCells; ++c)
    for (int p : surface.polygons[c])
      cellsOfPoint[p].push_back(static_cast<int>(c));
  for (const auto& cells : cellsOfPoint)
    for (size_t a = 0; a < cells.size(); ++a)
      for (size_t b = a + 1; b < cells.size(); ++b)
        if (axisOf[cells[a]] == axisOf[cells[b]] && planeOf[cells[a]] == planeOf[cells[b]])
          planes.Union(cells[a], cells[b]);
  // Offsets drawn in order of each group's first cell: deterministic.
  SplitMix64 rng{ seed };
  std::vector<double> offset(nCells, 0.0);
  std::vector<char> drawn(nCells, 0);
  int groups = 0;
  for (size_t c = 0; c < nCells; ++c)
  {
    const int r = planes.Find(static_cast<int>(c));
    if (!drawn[r])
    {
      drawn[r] = 1;
      offset[r] = (2.0 * rng.Uniform() - 1.0) * maxOffset(axisOf[r], planeOf[r]);
      ++groups;
    }
  }
  std::vector<Vec3> moved = surface.points;
  for (size_t p = 0; p < surface.points.size(); ++p)
  {
    for (int cell : cellsOfPoint[p])
    {
      moved[p][axisOf[cell]] = planeOf[cell] + offset[planes.Find(cell)];
    }
  }
  surface.points = std::move(moved);
  return groups;
}

int GenusOfEulerCharacteristic(int chi)
{
  return chi % 2 == 0 ? (2 - chi) / 2 : -1;
}

SurfaceMesh MakeVoxelPolycube(const SurfaceMesh& mesh, const VoxelOptions& options, VoxelReport* report)
{
  CheckParameter("PlaneJitter (voxels)", options.planeJitter, VoxelRange::planeJitter,
    "larger offsets can fold the polycube");
  VoxelReport local;
  VoxelReport& rep = report ? *report : local;
  const bool uniform = options.lattice == VoxelLattice::Uniform;
  VoxelGrid grid = uniform ? VoxelizeSurface(mesh, options.resolution)
                           : VoxelizeOnLines(mesh, QuantileLattice(mesh, options.resolution).data());
  RepairVoxels(grid, &rep);
  SurfaceMesh surface = VoxelBoundary(grid, options.triangulate);
  rep.meshGenus = GenusOfEulerCharacteristic(EulerCharacteristic(CleanSurface(mesh, 0.0, nullptr)));
  rep.polycubeGenus = GenusOfEulerCharacteristic(EulerCharacteristic(surface));
  if (options.planeJitter > 0.0)
  {
    const double cell = grid.lines[0][1] - grid.lines[0][0];
    rep.jitterPlanes = uniform ? JitterFacePlanes(surface, options.planeJitter * cell, options.seed)
                               : JitterFacePlanes(surface, NeighbouringIntervalBound(grid, options.planeJitter), options.seed);
  }
  return surface;
}

std::function<double(int axis, double plane)> NeighbouringIntervalBound(const VoxelGrid& grid, double fraction)
{
  return [lines = grid.lines, fraction](int axis, double plane) {
    const auto& l = lines[axis];
    const size_t i = std::lower_bound(l.begin(), l.end(), plane) - l.begin();
    double gap = INFINITY;
    if (i > 0)
      gap = std::min(gap, l[i] - l[i - 1]);
    if (i + 1 < l.size())
      gap = std::min(gap, l[i + 1] - l[i]);
    return fraction * gap;
  };
}

} // namespace polycube
