#include "Layout/HexBaseComplex.h"

#include "Common/Error.h"
#include "Common/GraphColoring.h"
#include "Common/UnionFind.h"

#include <algorithm>
#include <stdexcept>

namespace polycube
{

namespace
{

// Per lattice cell: bit a set when the cell's face on its low side along axis a is on a sheet.
std::vector<uint8_t> SheetFaces(const HexLattice& mesh, int64_t& sheets)
{
  const auto& size = mesh.lattice.size;
  std::vector<uint8_t> sheet(mesh.solid.size(), 0);
  std::vector<int8_t> solidOfFace;
  std::vector<int32_t> component;
  std::vector<int64_t> queue, members;
  for (int a = 0; a < 3; ++a)
  {
    const int u = (a + 1) % 3, w = (a + 2) % 3;
    const int64_t nu = size[u], nw = size[w];
    solidOfFace.assign(static_cast<size_t>(nu * nw), 0);
    auto cell = [&](int64_t t, int64_t iu, int64_t iw) {
      std::array<int64_t, 3> c;
      c[a] = t;
      c[u] = iu;
      c[w] = iw;
      return c;
    };
    for (int64_t t = 1; t < size[a]; ++t)
    {
      // How many of the two hexahedra of each face of the plane are inside: 2 inner face, 1 boundary face.
      for (int64_t iw = 0; iw < nw; ++iw)
        for (int64_t iu = 0; iu < nu; ++iu)
        {
          const auto below = cell(t - 1, iu, iw), above = cell(t, iu, iw);
          solidOfFace[static_cast<size_t>(iu + nu * iw)] = static_cast<int8_t>(
            mesh.Solid(below[0], below[1], below[2]) + mesh.Solid(above[0], above[1], above[2]));
        }
      component.assign(solidOfFace.size(), -1);
      for (int64_t start = 0; start < nu * nw; ++start)
      {
        if (solidOfFace[static_cast<size_t>(start)] != 2 || component[static_cast<size_t>(start)] >= 0)
          continue;
        // One 4-connected region of inner faces (every edge between two of them has four hexahedra: regular);
        // a sheet when one of its faces has a boundary face of the plane beside it (a valence-3 edge).
        bool seeded = false;
        queue.assign(1, start);
        members.clear();
        component[static_cast<size_t>(start)] = 1;
        while (!queue.empty())
        {
          const int64_t f = queue.back();
          queue.pop_back();
          members.push_back(f);
          const int64_t iu = f % nu, iw = f / nu;
          const int64_t du[4] = { 1, -1, 0, 0 }, dw[4] = { 0, 0, 1, -1 };
          for (int d = 0; d < 4; ++d)
          {
            const int64_t ju = iu + du[d], jw = iw + dw[d];
            if (ju < 0 || jw < 0 || ju >= nu || jw >= nw)
              continue;
            const int64_t g = ju + nu * jw;
            const int8_t s = solidOfFace[static_cast<size_t>(g)];
            if (s == 1)
              seeded = true;
            else if (s == 2 && component[static_cast<size_t>(g)] < 0)
            {
              component[static_cast<size_t>(g)] = 1;
              queue.push_back(g);
            }
          }
        }
        if (!seeded)
          continue;
        ++sheets;
        for (int64_t f : members)
        {
          const auto c = cell(t, f % nu, f / nu);
          sheet[mesh.Index(c[0], c[1], c[2])] |= static_cast<uint8_t>(1u << a);
        }
      }
    }
  }
  return sheet;
}

// Hex-mesh edges with valence 1 or 3, as straight runs; throws on two hexahedra meeting only along an edge.
void SingularEdges(const HexLattice& mesh, HexBaseComplex& result)
{
  const auto& size = mesh.lattice.size;
  for (int a = 0; a < 3; ++a)
  {
    const int u = (a + 1) % 3, w = (a + 2) % 3;
    for (int64_t iw = 0; iw <= size[w]; ++iw)
      for (int64_t iu = 0; iu <= size[u]; ++iu)
      {
        SingularRun run;
        for (int64_t t = 0; t <= size[a]; ++t)
        {
          int valence = 0, diagonal = 0;
          if (t < size[a])
          {
            bool s[2][2];
            for (int du = 0; du < 2; ++du)
              for (int dw = 0; dw < 2; ++dw)
              {
                std::array<int64_t, 3> c;
                c[a] = t;
                c[u] = iu - 1 + du;
                c[w] = iw - 1 + dw;
                s[du][dw] = mesh.Solid(c[0], c[1], c[2]);
                valence += s[du][dw];
              }
            diagonal = valence == 2 && s[0][0] == s[1][1];
          }
          if (diagonal)
          {
            std::array<int64_t, 3> p;
            p[a] = t;
            p[u] = iu;
            p[w] = iw;
            const Vec3 x = mesh.lattice.Point(p[0], p[1], p[2]);
            throw InputError(Message("two hexahedra meet only along the edge at (", x[0], ", ", x[1], ", ", x[2],
              ") along ", AxisName(a), ": the polycube is not manifold there"));
          }
          const bool singular = valence == 1 || valence == 3;
          if (run.length > 0 && (!singular || valence != run.valence))
          {
            result.singularRuns.push_back(run);
            run.length = 0;
          }
          if (singular)
          {
            if (run.length == 0)
            {
              run.axis = a;
              run.start[a] = t;
              run.start[u] = iu;
              run.start[w] = iw;
              run.valence = valence;
            }
            ++run.length;
            ++result.numberOfSingularEdges;
          }
        }
      }
  }
}

} // namespace

HexBaseComplex ComputeHexBaseComplex(const HexLattice& mesh, bool keepBlockOfCell)
{
  HexBaseComplex result;
  result.numberOfHexahedra = mesh.numberOfHexahedra;
  SingularEdges(mesh, result);
  const std::vector<uint8_t> sheet = SheetFaces(mesh, result.numberOfSheets);
  const auto& size = mesh.lattice.size;
  // Hexahedra joined across every inner face that is not on a sheet.
  UnionFind sets(mesh.solid.size());
  mesh.ForEachSolidCell([&](int64_t i, int64_t j, int64_t k, size_t c) {
    const int64_t next[3][3] = { { i + 1, j, k }, { i, j + 1, k }, { i, j, k + 1 } };
    for (int a = 0; a < 3; ++a)
      if (mesh.Solid(next[a][0], next[a][1], next[a][2]))
      {
        const size_t n = mesh.Index(next[a][0], next[a][1], next[a][2]);
        if (!(sheet[n] & (1u << a)))
          sets.Union(static_cast<int>(n), static_cast<int>(c));
      }
  });
  // Blocks numbered in the order of their first cell; each one's box and cell count.
  std::vector<int32_t> blockOfCell(mesh.solid.size(), -1);
  std::vector<int32_t> blockOfRoot(mesh.solid.size(), -1);
  mesh.ForEachSolidCell([&](int64_t i, int64_t j, int64_t k, size_t c) {
    int32_t& b = blockOfRoot[static_cast<size_t>(sets.Find(static_cast<int>(c)))];
    if (b < 0)
    {
      b = static_cast<int32_t>(result.blocks.size());
      HexBlock block;
      block.low = { i, j, k };
      block.high = { i + 1, j + 1, k + 1 };
      result.blocks.push_back(block);
    }
    HexBlock& block = result.blocks[static_cast<size_t>(b)];
    const int64_t p[3] = { i, j, k };
    for (int a = 0; a < 3; ++a)
    {
      block.low[a] = std::min(block.low[a], p[a]);
      block.high[a] = std::max(block.high[a], p[a] + 1);
    }
    ++block.cells;
    blockOfCell[c] = b;
  });
  blockOfRoot = std::vector<int32_t>();
  result.numberOfBlocks = static_cast<int64_t>(result.blocks.size());
  for (size_t b = 0; b < result.blocks.size(); ++b)
  {
    const HexBlock& block = result.blocks[b];
    const int64_t box = (block.high[0] - block.low[0]) * (block.high[1] - block.low[1]) * (block.high[2] - block.low[2]);
    if (box != block.cells)
      throw std::logic_error(Message("hex block ", b, " is not a cuboid (", block.cells, " cells in a box of ", box,
        "): a bug in the hex base complex, please report it with the input"));
  }
  // Blocks sharing a face (across a sheet) get different colours.
  std::vector<std::vector<int>> adjacency(result.blocks.size());
  for (int64_t k = 0; k < size[2]; ++k)
    for (int64_t j = 0; j < size[1]; ++j)
      for (int64_t i = 0; i < size[0]; ++i)
      {
        const size_t c = mesh.Index(i, j, k);
        if (!sheet[c])
          continue;
        const int64_t previous[3][3] = { { i - 1, j, k }, { i, j - 1, k }, { i, j, k - 1 } };
        for (int a = 0; a < 3; ++a)
          if (sheet[c] & (1u << a))
          {
            const int x = blockOfCell[c];
            const int y = blockOfCell[mesh.Index(previous[a][0], previous[a][1], previous[a][2])];
            if (x != y)
            {
              adjacency[static_cast<size_t>(x)].push_back(y);
              adjacency[static_cast<size_t>(y)].push_back(x);
            }
          }
      }
  for (auto& neighbours : adjacency)
  {
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
  }
  result.blockColor = GreedyColoring(adjacency);
  if (keepBlockOfCell)
    result.blockOfCell = std::move(blockOfCell);
  return result;
}

int64_t HexBlocks(const Polycube& polycube)
{
  return ComputeHexBaseComplex(BuildHexLattice(polycube, GridMode::CornerPlanes), false).numberOfBlocks;
}

} // namespace polycube
