#include "Volume/HexPadding.h"

#include "Common/Error.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace polycube
{

namespace
{
// VTK_HEXAHEDRON's faces, each turning counter-clockwise seen from outside.
constexpr int kHexFaces[6][4] = { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 }, { 0, 3, 2, 1 },
  { 4, 5, 6, 7 } };

struct QuadKeyHash
{
  size_t operator()(const std::array<int, 4>& k) const
  {
    size_t h = 0;
    for (int v : k)
      h = h * 1000003u ^ static_cast<size_t>(v);
    return h;
  }
};

std::array<int, 4> SortedKey(std::array<int, 4> q)
{
  std::sort(q.begin(), q.end());
  return q;
}
} // namespace

std::vector<BoundaryQuad> BoundaryQuads(const HexahedralMesh& mesh)
{
  std::unordered_map<std::array<int, 4>, int, QuadKeyHash> uses;
  uses.reserve(3 * mesh.hexahedra.size());
  for (const auto& hex : mesh.hexahedra)
    for (const auto& face : kHexFaces)
      ++uses[SortedKey({ hex[face[0]], hex[face[1]], hex[face[2]], hex[face[3]] })];
  std::vector<BoundaryQuad> quads;
  for (size_t h = 0; h < mesh.hexahedra.size(); ++h)
    for (const auto& face : kHexFaces)
    {
      const auto& hex = mesh.hexahedra[h];
      const std::array<int, 4> q{ hex[face[0]], hex[face[1]], hex[face[2]], hex[face[3]] };
      const int n = uses[SortedKey(q)];
      if (n > 2)
        throw InputError(Message("a face of hexahedron ", h, " is shared by ", n, " hexahedra: not a hex mesh of "
          "a solid"));
      if (n == 1)
        quads.push_back({ q, static_cast<int>(h) });
    }
  return quads;
}

std::vector<char> BoundaryPoints(const HexahedralMesh& mesh)
{
  std::vector<char> boundary(mesh.points.size(), 0);
  for (const auto& q : BoundaryQuads(mesh))
    for (int p : q.points)
      boundary[p] = 1;
  return boundary;
}

std::vector<std::array<char, 6>> BoundaryFaceDirections(
  const std::vector<BoundaryQuad>& quads, const std::vector<Vec3>& points)
{
  std::vector<std::array<char, 6>> directions(points.size(), std::array<char, 6>{ 0, 0, 0, 0, 0, 0 });
  for (const auto& q : quads)
  {
    const Vec3& a = points[q.points[0]];
    const Vec3 n = Cross(points[q.points[1]] - a, points[q.points[3]] - a);
    int axis = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(n[k]) > std::abs(n[axis]))
        axis = k;
    for (int p : q.points)
      directions[p][2 * axis + (n[axis] > 0 ? 0 : 1)] = 1;
  }
  return directions;
}

PaddedHexMesh PadBoundary(const HexahedralMesh& input)
{
  PaddedHexMesh padded;
  padded.mesh = input;
  HexahedralMesh& mesh = padded.mesh;
  const std::vector<BoundaryQuad> quads = BoundaryQuads(input);
  const int oldPoints = static_cast<int>(input.points.size());
  std::vector<int> copy(input.points.size(), -1);
  for (const auto& q : quads)
    for (int p : q.points)
      if (copy[p] < 0)
      {
        copy[p] = static_cast<int>(mesh.points.size());
        mesh.points.push_back(input.points[p]);
        padded.copyOf.push_back(p);
      }
  // Each old boundary point's shortest edge and the distinct axis normals of the quads around it.
  std::vector<double> shortest(input.points.size(), INFINITY);
  for (const auto& hex : input.hexahedra)
    for (const auto& [a, b] : kHexEdges)
    {
      const double length = Norm(input.points[hex[b]] - input.points[hex[a]]);
      shortest[hex[a]] = std::min(shortest[hex[a]], length);
      shortest[hex[b]] = std::min(shortest[hex[b]], length);
    }
  const std::vector<std::array<char, 6>> normals = BoundaryFaceDirections(quads, input.points);
  for (int p = 0; p < oldPoints; ++p)
  {
    if (copy[p] < 0)
      continue;
    Vec3 in{ 0, 0, 0 };
    int first = -1;
    for (int label = 0; label < 6; ++label)
      if (normals[p][label])
      {
        in[label / 2] -= label % 2 == 0 ? 1.0 : -1.0;
        first = first < 0 ? label : first;
      }
    // Opposite faces at one point (a plate that plane merging made one cell thick, or thinner) cancel: the
    // first face's way in, so the layer keeps a thickness.
    if (in == Vec3{ 0, 0, 0 } && first >= 0)
      in[first / 2] = first % 2 == 0 ? -1.0 : 1.0;
    mesh.points[p] = mesh.points[p] + (0.25 * shortest[p]) * in;
  }
  for (const auto& q : quads)
  {
    mesh.hexahedra.push_back({ q.points[0], q.points[1], q.points[2], q.points[3], copy[q.points[0]],
      copy[q.points[1]], copy[q.points[2]], copy[q.points[3]] });
    if (!input.references.empty())
      mesh.references.push_back(input.references[q.hexahedron]);
  }
  return padded;
}

} // namespace polycube
