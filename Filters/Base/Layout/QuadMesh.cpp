#include "Layout/QuadMesh.h"

#include "Common/Error.h"
#include "Polycube/FaceRows.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace polycube
{

namespace
{

uint64_t PointKey(int64_t i, int64_t j, int64_t k)
{
  return (static_cast<uint64_t>(i) << 42) | (static_cast<uint64_t>(j) << 21) | static_cast<uint64_t>(k);
}

// Every unit square of the lattice on every face is a quad; points are the lattice's grid points.
QuadMesh UnitSquares(const Polycube& p, const PolycubeLattice& lattice)
{
  QuadMesh mesh;
  std::unordered_map<uint64_t, int> pointId;
  auto point = [&](const std::array<int64_t, 3>& index) {
    const auto [it, inserted] = pointId.emplace(PointKey(index[0], index[1], index[2]), 0);
    if (inserted)
    {
      it->second = static_cast<int>(mesh.points.size());
      mesh.points.push_back(lattice.Point(index[0], index[1], index[2]));
    }
    return it->second;
  };
  for (size_t f = 0; f < p.faces.size(); ++f)
  {
    const PolycubeFace& face = p.faces[f];
    const int n = LabelAxis(face.label), u = (n + 1) % 3, w = (n + 2) % 3;
    const int64_t plane = lattice.corner[face.loops[0][0]][n];
    ForEachFaceRow(p, static_cast<int>(f), lattice.corner, u, w, [&](int64_t j, int64_t u0, int64_t u1) {
      for (int64_t i = u0; i < u1; ++i)
      {
        std::array<int, 4> q;
        const int du[4] = { 0, 1, 1, 0 }, dw[4] = { 0, 0, 1, 1 };
        for (int c = 0; c < 4; ++c)
        {
          std::array<int64_t, 3> index;
          index[n] = plane;
          index[u] = i + du[c];
          index[w] = j + dw[c];
          q[c] = point(index);
        }
        if (LabelSign(face.label) < 0)
          std::reverse(q.begin(), q.end());
        mesh.quads.push_back(q);
        mesh.quadFace.push_back(static_cast<int>(f));
      }
    });
  }
  // A valid polycube gives a closed, welded surface: each edge in exactly two quads, once each way.
  std::unordered_map<uint64_t, int> directed;
  directed.reserve(4 * mesh.quads.size());
  auto edgeKey = [](int a, int b) { return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b); };
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k)
      ++directed[edgeKey(q[k], q[(k + 1) % 4])];
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k)
    {
      const auto twin = directed.find(edgeKey(q[(k + 1) % 4], q[k]));
      if (directed[edgeKey(q[k], q[(k + 1) % 4])] != 1 || twin == directed.end() || twin->second != 1)
      {
        const Vec3& a = mesh.points[q[k]];
        throw InputError(Message("the quad mesh is not closed near grid point (", a[0], ", ", a[1], ", ", a[2],
          "): the polycube's faces do not meet edge to edge (an invalid or self-intersecting polycube)"));
      }
    }
  return mesh;
}

} // namespace

QuadMesh BuildQuadMesh(const Polycube& pc, GridMode mode)
{
  return UnitSquares(pc, MakeLattice(pc, mode));
}

QuadMesh BuildQuadMesh(const Polycube& pc, const PolycubeLattice& lattice)
{
  return UnitSquares(pc, lattice);
}

} // namespace polycube
