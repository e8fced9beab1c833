#include "Layout/QuadLayout.h"

#include "Common/Error.h"
#include "Common/GraphColoring.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace polycube
{

namespace
{

// Half-edge h = 4 * quad + k runs from quads[quad][k] to quads[quad][k + 1].
class QuadHalfEdges
{
public:
  explicit QuadHalfEdges(const QuadMesh& mesh)
    : Mesh(mesh)
  {
    const int n = static_cast<int>(mesh.quads.size()) * 4;
    this->Twin.assign(n, -1);
    this->Outgoing.assign(mesh.points.size(), -1);
    std::unordered_map<uint64_t, int> byEnds;
    byEnds.reserve(n);
    for (int h = 0; h < n; ++h)
    {
      byEnds.emplace(Key(this->From(h), this->To(h)), h);
      if (this->Outgoing[this->From(h)] < 0)
        this->Outgoing[this->From(h)] = h;
    }
    for (int h = 0; h < n; ++h)
    {
      const auto it = byEnds.find(Key(this->To(h), this->From(h)));
      if (it == byEnds.end())
      {
        throw InputError(Message("the quad mesh is open at edge (", this->From(h), ", ", this->To(h), ")"));
      }
      this->Twin[h] = it->second;
    }
  }

  int From(int h) const { return this->Mesh.quads[h / 4][h % 4]; }
  int To(int h) const { return this->Mesh.quads[h / 4][(h + 1) % 4]; }
  int Prev(int h) const { return 4 * (h / 4) + (h + 3) % 4; }
  int Quad(int h) const { return h / 4; }
  // The next outgoing half-edge around From(h).
  int Rotate(int h) const { return this->Twin[this->Prev(h)]; }
  // Undirected edge id: the smaller of the two half-edges.
  int Edge(int h) const { return std::min(h, this->Twin[h]); }

  std::vector<int> Twin;
  std::vector<int> Outgoing; // one outgoing half-edge per point, -1 for unused points

private:
  static uint64_t Key(int a, int b) { return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b); }
  const QuadMesh& Mesh;
};

} // namespace

QuadLayout ComputeQuadLayout(const QuadMesh& mesh)
{
  QuadLayout layout;
  if (mesh.quads.empty())
    throw InputError("the quad mesh is empty");
  const QuadHalfEdges he(mesh);
  const int nPoints = static_cast<int>(mesh.points.size());
  const int nHalf = static_cast<int>(mesh.quads.size()) * 4;

  layout.valence.assign(nPoints, 0);
  for (int p = 0; p < nPoints; ++p)
  {
    const int start = he.Outgoing[p];
    if (start < 0)
      continue;
    int h = start, count = 0;
    do
    {
      ++count;
      h = he.Rotate(h);
      if (count > nHalf)
        throw InputError(Message("the quad mesh is non-manifold at point ", p));
    } while (h != start);
    layout.valence[p] = count;
  }
  // A manifold quad mesh has one fan per point: every outgoing half-edge must be reached by rotation.
  std::vector<int> outgoingCount(nPoints, 0);
  for (int h = 0; h < nHalf; ++h)
    ++outgoingCount[he.From(h)];
  for (int p = 0; p < nPoints; ++p)
    if (outgoingCount[p] != layout.valence[p])
      throw InputError(Message("the quad mesh is non-manifold at point ", p, " (several fans)"));

  auto singular = [&](int p) { return layout.valence[p] != 4; };
  for (int p = 0; p < nPoints; ++p)
    if (he.Outgoing[p] >= 0 && singular(p))
      ++layout.numberOfSingular;

  // Separatrices: from each singular vertex along each incident edge, straight on through regular vertices.
  std::vector<char> onSeparatrix(nHalf, 0); // indexed by undirected edge id
  for (int s = 0; s < nPoints; ++s)
  {
    if (he.Outgoing[s] < 0 || !singular(s))
      continue;
    int start = he.Outgoing[s];
    for (int r = 0; r < layout.valence[s]; ++r, start = he.Rotate(start))
    {
      if (onSeparatrix[he.Edge(start)])
        continue;
      std::vector<int> chain{ s };
      int h = start;
      while (true)
      {
        onSeparatrix[he.Edge(h)] = 1;
        const int v = he.To(h);
        chain.push_back(v);
        if (singular(v))
          break;
        // At a regular vertex the straight continuation is two rotations past the way back.
        h = he.Rotate(he.Rotate(he.Twin[h]));
        if (onSeparatrix[he.Edge(h)])
          break; // cannot happen on a closed manifold mesh; kept as a guard against loops
      }
      layout.separatrices.push_back(std::move(chain));
    }
  }

  // Patches: quads connected across edges that are not on a separatrix.
  const int nQuads = static_cast<int>(mesh.quads.size());
  layout.patchOfQuad.assign(nQuads, -1);
  std::vector<int> stack;
  for (int seed = 0; seed < nQuads; ++seed)
  {
    if (layout.patchOfQuad[seed] >= 0)
      continue;
    const int id = layout.numberOfPatches++;
    layout.patchOfQuad[seed] = id;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int q = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k)
      {
        const int h = 4 * q + k;
        if (onSeparatrix[he.Edge(h)])
          continue;
        const int n = he.Quad(he.Twin[h]);
        if (layout.patchOfQuad[n] < 0)
        {
          layout.patchOfQuad[n] = id;
          stack.push_back(n);
        }
      }
    }
  }

  // Rectangle check per patch: Euler characteristic 1 (a disk), no slit (a separatrix edge with the patch on
  // both sides), and around each boundary vertex one run of the patch's quads: 4 runs of length 1 (corners),
  // none of length >= 3 (concave corners).
  const int nPatches = layout.numberOfPatches;
  std::vector<long> faces(nPatches, 0), edges2(nPatches, 0), vertices(nPatches, 0), corners(nPatches, 0);
  std::vector<char> bad(nPatches, 0);
  for (int q = 0; q < nQuads; ++q)
    ++faces[layout.patchOfQuad[q]];
  for (int h = 0; h < nHalf; ++h)
  {
    const int p = layout.patchOfQuad[he.Quad(h)];
    const int other = layout.patchOfQuad[he.Quad(he.Twin[h])];
    edges2[p] += (other == p) ? 1 : 2; // interior edges are seen from both sides
    if (other == p && onSeparatrix[he.Edge(h)])
      bad[p] = 1;
  }
  for (int v = 0; v < nPoints; ++v)
  {
    if (he.Outgoing[v] < 0)
      continue;
    // Runs of consecutive quads of one patch around v (the quad of outgoing half-edge h, in rotation order).
    std::vector<int> around;
    int h = he.Outgoing[v];
    for (int r = 0; r < layout.valence[v]; ++r, h = he.Rotate(h))
      around.push_back(layout.patchOfQuad[he.Quad(h)]);
    const int n = static_cast<int>(around.size());
    bool allSame = std::all_of(around.begin(), around.end(), [&](int p) { return p == around[0]; });
    if (allSame)
    {
      ++vertices[around[0]];
      continue;
    }
    int first = 0;
    while (around[first] == around[(first + n - 1) % n])
      ++first;
    std::vector<int> runsOfPatch;
    for (int i = 0; i < n;)
    {
      const int p = around[(first + i) % n];
      int length = 0;
      while (i < n && around[(first + i) % n] == p)
      {
        ++length;
        ++i;
      }
      ++vertices[p];
      if (length == 1)
        ++corners[p];
      else if (length >= 3)
        bad[p] = 1;
      runsOfPatch.push_back(p);
    }
    std::sort(runsOfPatch.begin(), runsOfPatch.end());
    if (std::adjacent_find(runsOfPatch.begin(), runsOfPatch.end()) != runsOfPatch.end())
      bad[*std::adjacent_find(runsOfPatch.begin(), runsOfPatch.end())] = 1; // the patch pinches at v
  }
  layout.patchIsRectangle.assign(nPatches, 0);
  for (int p = 0; p < nPatches; ++p)
  {
    const long chi = vertices[p] - edges2[p] / 2 + faces[p];
    layout.patchIsRectangle[p] = (!bad[p] && chi == 1 && corners[p] == 4) ? 1 : 0;
    if (!layout.patchIsRectangle[p])
      ++layout.nonRectangularPatches;
  }

  std::vector<std::vector<int>> neighbors(nPatches);
  for (int h = 0; h < nHalf; ++h)
  {
    const int a = layout.patchOfQuad[he.Quad(h)], b = layout.patchOfQuad[he.Quad(he.Twin[h])];
    if (a != b)
      neighbors[a].push_back(b);
  }
  for (auto& n : neighbors)
  {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  layout.patchColor = GreedyColoring(neighbors);
  return layout;
}

} // namespace polycube
