#include "Layout/BaseComplex.h"

#include "Common/Error.h"
#include "Polycube/PlaneRanks.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <unordered_map>

namespace polycube
{

namespace
{

using Point = std::array<int, 3>; // ranks
using Dir = std::array<int, 3>;   // a unit axis vector

Dir Negate(const Dir& d) { return { -d[0], -d[1], -d[2] }; }
Dir CrossDir(const Dir& a, const Dir& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
int DotDir(const Dir& a, const Dir& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
int AxisOf(const Dir& d) { return d[0] != 0 ? 0 : (d[1] != 0 ? 1 : 2); }
Dir Toward(const Point& from, const Point& to)
{
  Dir d{ 0, 0, 0 };
  for (int a = 0; a < 3; ++a)
    d[a] = to[a] > from[a] ? 1 : (to[a] < from[a] ? -1 : 0);
  return d;
}
uint64_t PairKey(int a, int b) { return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b); }

// A grid direction leaving a corner: along a polycube edge (to `neighbor`) or into the inside of `face`.
struct Slot
{
  int neighbor = -1;
  int face = -1;
  Dir dir{ 0, 0, 0 };
};

// A boundary segment of a face (one polycube edge), constant on `fixedAxis`: from corner `low` to corner
// `high` along the face's other in-plane axis.
struct Segment
{
  int fixed = 0, lo = 0, hi = 0;
  int low = -1, high = -1;
};

// A separatrix piece inside a face: constant on `fixedAxis`, from `lo` to `hi` along the other in-plane axis.
struct InsidePiece
{
  int fixedAxis = 0, fixed = 0, lo = 0, hi = 0;
};

class Tracer
{
public:
  Tracer(const Polycube& pc, bool withSeparatrices)
    : Pc(pc)
    , Ranks(RankPlanes(pc))
    , KeepPolylines(withSeparatrices)
  {
    this->BuildHalfEdges();
    this->BuildFans();
    this->BuildSegments();
  }

  BaseComplex Run()
  {
    BaseComplex bc;
    const int nCorners = static_cast<int>(this->Pc.corners.size());
    bc.cornerValence.resize(nCorners);
    int64_t singularValence = 0;
    for (int c = 0; c < nCorners; ++c)
    {
      bc.cornerValence[c] = this->Valence(c);
      if (this->Singular(c))
      {
        ++bc.numberOfSingular;
        singularValence += bc.cornerValence[c];
      }
    }
    for (int c = 0; c < nCorners; ++c)
    {
      if (!this->Singular(c))
        continue;
      for (int s = this->FanStart[c]; s < this->FanStart[c + 1]; ++s)
        if (!this->Used[s])
        {
          std::vector<Point> points;
          this->Trace(c, s, points);
          ++bc.numberOfSeparatrices;
          if (this->KeepPolylines)
            bc.separatrices.push_back(this->Coordinates(points));
        }
    }
    bc.numberOfCrossings = this->CountCrossings();
    if (singularValence % 4 != 0)
      throw std::logic_error(Message("internal error: the singular valences add up to ", singularValence,
        ", not a multiple of 4; please report this polycube"));
    bc.numberOfPatches = singularValence / 4 + bc.numberOfCrossings;
    return bc;
  }

private:
  const Point& P(int corner) const { return this->Ranks.corner[corner]; }
  int Valence(int c) const { return this->FanStart[c + 1] - this->FanStart[c]; }
  bool Singular(int c) const { return this->Valence(c) != 4; }
  Dir Normal(int face) const
  {
    Dir n{ 0, 0, 0 };
    n[LabelAxis(this->Pc.faces[face].label)] = LabelSign(this->Pc.faces[face].label);
    return n;
  }

  // Every loop edge is a half-edge of its face; each must have its twin on another face.
  void BuildHalfEdges()
  {
    for (size_t f = 0; f < this->Pc.faces.size(); ++f)
      for (const auto& loop : this->Pc.faces[f].loops)
        for (size_t i = 0; i < loop.size(); ++i)
        {
          const int a = loop[i], b = loop[(i + 1) % loop.size()];
          if (!this->HalfFace.emplace(PairKey(a, b), static_cast<int>(f)).second)
            throw InputError(Message("the edge from corner ", a, " to corner ", b, " is on two faces' loops in the "
              "same direction (faces ", this->HalfFace[PairKey(a, b)], " and ", f, "): not an oriented polycube"));
        }
    for (const auto& [key, face] : this->HalfFace)
    {
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      if (!this->HalfFace.count(PairKey(b, a)))
        throw InputError(Message("the edge between corners ", a, " and ", b, " is on face ", face,
          " only: the polycube's surface is not closed"));
      if (a < b)
        this->EdgeId.emplace(key, static_cast<int>(this->EdgeId.size()));
    }
    this->OnSeparatrix.assign(this->EdgeId.size(), 0);
    this->EdgeCrossings.assign(this->EdgeId.size(), 0);
  }

  int Edge(int a, int b) const { return this->EdgeId.at(a < b ? PairKey(a, b) : PairKey(b, a)); }

  // The grid directions around each corner in counter-clockwise order on the surface: each face's wedge at
  // the corner (from its outgoing loop edge, turning counter-clockwise about the face's normal, to its
  // incoming one) gives its outgoing edge and one interior direction per extra right angle; the next wedge
  // is the one whose outgoing edge is this one's incoming edge.
  void BuildFans()
  {
    struct Wedge
    {
      int face, out, in, rightAngles;
      Dir dirOut;
    };
    const int nCorners = static_cast<int>(this->Pc.corners.size());
    std::vector<std::vector<Wedge>> wedges(nCorners);
    for (size_t f = 0; f < this->Pc.faces.size(); ++f)
    {
      const Dir n = this->Normal(static_cast<int>(f));
      for (const auto& loop : this->Pc.faces[f].loops)
        for (size_t i = 0; i < loop.size(); ++i)
        {
          const int c = loop[i], out = loop[(i + 1) % loop.size()], in = loop[(i + loop.size() - 1) % loop.size()];
          const Dir dOut = Toward(this->P(c), this->P(out)), dIn = Toward(this->P(c), this->P(in));
          const Dir once = CrossDir(n, dOut); // dOut turned a right angle counter-clockwise about n
          int rightAngles = 0;
          if (dIn == once)
            rightAngles = 1;
          else if (dIn == Negate(dOut))
            rightAngles = 2;
          else if (dIn == Negate(once))
            rightAngles = 3;
          else
            throw InputError(Message("face ", f, " turns back on itself at corner ", c));
          wedges[c].push_back({ static_cast<int>(f), out, in, rightAngles, dOut });
        }
    }
    this->FanStart.assign(nCorners + 1, 0);
    for (int c = 0; c < nCorners; ++c)
    {
      const auto& w = wedges[c];
      if (w.empty())
        throw InputError(Message("corner ", c, " is on no face's loop"));
      std::vector<char> visited(w.size(), 0);
      size_t current = 0;
      for (size_t count = 0; count < w.size(); ++count)
      {
        visited[current] = 1;
        const Wedge& wedge = w[current];
        Slot edge;
        edge.neighbor = wedge.out;
        edge.dir = wedge.dirOut;
        this->Slots.push_back(edge);
        const Dir n = this->Normal(wedge.face);
        Dir d = wedge.dirOut;
        for (int k = 1; k < wedge.rightAngles; ++k)
        {
          d = CrossDir(n, d);
          Slot inside;
          inside.face = wedge.face;
          inside.dir = d;
          this->Slots.push_back(inside);
        }
        size_t next = w.size();
        for (size_t j = 0; j < w.size(); ++j)
          if (w[j].out == wedge.in)
            next = j;
        if (count + 1 < w.size() && (next == w.size() || visited[next]))
          throw InputError(Message("the faces around corner ", c, " do not form one fan (the surface is not ",
            "manifold there)"));
        current = next;
      }
      if (current != 0)
        throw InputError(Message("the faces around corner ", c, " do not close into one fan"));
      this->FanStart[c + 1] = static_cast<int>(this->Slots.size());
    }
    this->Used.assign(this->Slots.size(), 0);
  }

  // Per face and axis: its boundary segments constant on that axis, sorted by that coordinate.
  void BuildSegments()
  {
    this->FaceSegments.resize(this->Pc.faces.size());
    for (size_t f = 0; f < this->Pc.faces.size(); ++f)
    {
      for (const auto& loop : this->Pc.faces[f].loops)
        for (size_t i = 0; i < loop.size(); ++i)
        {
          const int a = loop[i], b = loop[(i + 1) % loop.size()];
          const int along = AxisOf(Toward(this->P(a), this->P(b)));
          const int n = LabelAxis(this->Pc.faces[f].label);
          const int fixedAxis = 3 - n - along;
          Segment s;
          s.fixed = this->P(a)[fixedAxis];
          const bool up = this->P(a)[along] < this->P(b)[along];
          s.low = up ? a : b;
          s.high = up ? b : a;
          s.lo = this->P(s.low)[along];
          s.hi = this->P(s.high)[along];
          this->FaceSegments[f][fixedAxis].push_back(s);
        }
      for (auto& list : this->FaceSegments[f])
        std::sort(list.begin(), list.end(), [](const Segment& x, const Segment& y) { return x.fixed < y.fixed; });
    }
    this->Inside.resize(this->Pc.faces.size());
  }

  int SlotOf(int corner, int neighbor) const
  {
    for (int s = this->FanStart[corner]; s < this->FanStart[corner + 1]; ++s)
      if (this->Slots[s].neighbor == neighbor)
        return s;
    throw std::logic_error("internal error: a polycube edge has no grid direction at its corner");
  }
  int InsideSlotOf(int corner, int face, const Dir& dir) const
  {
    for (int s = this->FanStart[corner]; s < this->FanStart[corner + 1]; ++s)
      if (this->Slots[s].face == face && this->Slots[s].dir == dir)
        return s;
    throw std::logic_error("internal error: a separatrix reached a corner from inside a face it has no grid "
                           "direction into; please report this polycube");
  }

  // From `start` (a grid point of `face`, on its boundary) into the face along `dir`: the first boundary
  // segment touched, and where.
  const Segment& Ray(int face, const Point& start, const Dir& dir, int& hitAt) const
  {
    const int along = AxisOf(dir), sign = dir[along];
    const int n = LabelAxis(this->Pc.faces[face].label);
    const int other = 3 - n - along;
    const auto& list = this->FaceSegments[face][along];
    const int from = start[along], line = start[other];
    if (sign > 0)
    {
      auto it = std::upper_bound(list.begin(), list.end(), from, [](int v, const Segment& s) { return v < s.fixed; });
      for (; it != list.end(); ++it)
        if (it->lo <= line && line <= it->hi)
        {
          hitAt = it->fixed;
          return *it;
        }
    }
    else
    {
      auto it = std::lower_bound(list.begin(), list.end(), from, [](const Segment& s, int v) { return s.fixed < v; });
      while (it != list.begin())
      {
        --it;
        if (it->lo <= line && line <= it->hi)
        {
          hitAt = it->fixed;
          return *it;
        }
      }
    }
    throw std::logic_error(Message("internal error: a separatrix leaves face ", face,
      " without meeting its boundary; please report this polycube"));
  }

  // The face on the other side of the edge (a, b) from `face`, and whether the edge is convex.
  int Across(int face, int a, int b, bool& convex) const
  {
    int from = a, to = b;
    if (this->HalfFace.at(PairKey(a, b)) != face)
      std::swap(from, to);
    const int other = this->HalfFace.at(PairKey(to, from));
    const Dir d = Toward(this->P(from), this->P(to));
    convex = DotDir(this->Normal(other), CrossDir(this->Normal(face), d)) < 0;
    return other;
  }

  // One separatrix from singular corner `corner` along its slot `slot`, to the next singular corner.
  void Trace(int corner, int slot, std::vector<Point>& points)
  {
    points.push_back(this->P(corner));
    this->Used[slot] = 1;
    while (true)
    {
      const Slot s = this->Slots[slot];
      int arrival = -1;
      if (s.neighbor >= 0)
      {
        this->OnSeparatrix[this->Edge(corner, s.neighbor)] = 1;
        arrival = this->SlotOf(s.neighbor, corner);
        corner = s.neighbor;
        points.push_back(this->P(corner));
      }
      else
        corner = this->TraceInside(s.face, this->P(corner), s.dir, points, arrival);
      this->Used[arrival] = 1;
      if (this->Singular(corner))
        return;
      // At a regular corner the straight continuation is two grid directions further round.
      const int index = arrival - this->FanStart[corner];
      slot = this->FanStart[corner] + (index + 2) % 4;
      this->Used[slot] = 1;
    }
  }

  // Straight on through face insides (crossing edges) from `start` until a corner; returns it and the slot
  // the separatrix arrives by.
  int TraceInside(int face, Point start, Dir dir, std::vector<Point>& points, int& arrival)
  {
    while (true)
    {
      int hitAt = 0;
      const Segment& seg = this->Ray(face, start, dir, hitAt);
      const int along = AxisOf(dir);
      const int n = LabelAxis(this->Pc.faces[face].label);
      const int other = 3 - n - along;
      Point end = start;
      end[along] = hitAt;
      this->Inside[face].push_back({ other, start[other], std::min(start[along], hitAt), std::max(start[along], hitAt) });
      points.push_back(end);
      const int line = start[other];
      if (line == seg.lo || line == seg.hi)
      {
        const int corner = line == seg.lo ? seg.low : seg.high;
        arrival = this->InsideSlotOf(corner, face, Negate(dir));
        return corner;
      }
      // The inside of a polycube edge: over it onto the neighbouring face, away from the edge.
      ++this->EdgeCrossings[this->Edge(seg.low, seg.high)];
      bool convex = false;
      const int next = this->Across(face, seg.low, seg.high, convex);
      dir = convex ? Negate(this->Normal(face)) : this->Normal(face);
      face = next;
      start = end;
    }
  }

  // Regular points where two separatrices cross: inside faces (a sweep per face), inside edges that carry a
  // separatrix, and regular corners passed both ways.
  int64_t CountCrossings() const
  {
    int64_t crossings = 0;
    for (size_t f = 0; f < this->Pc.faces.size(); ++f)
      crossings += this->CrossingsInside(static_cast<int>(f));
    for (size_t e = 0; e < this->OnSeparatrix.size(); ++e)
      if (this->OnSeparatrix[e])
        crossings += this->EdgeCrossings[e];
    for (size_t c = 0; c + 1 < this->FanStart.size(); ++c)
    {
      const int ci = static_cast<int>(c);
      if (this->Singular(ci))
        continue;
      int used = 0;
      for (int s = this->FanStart[ci]; s < this->FanStart[ci + 1]; ++s)
        used += this->Used[s];
      if (used == 4)
        ++crossings;
    }
    return crossings;
  }

  // Pieces along u (constant w) against pieces along w (constant u), strictly inside each other: a sweep
  // along u with a Fenwick tree over the compressed w values of the open u-pieces.
  int64_t CrossingsInside(int face) const
  {
    const auto& pieces = this->Inside[face];
    if (pieces.size() < 2)
      return 0;
    const int n = LabelAxis(this->Pc.faces[face].label), u = (n + 1) % 3, w = (n + 2) % 3;
    struct Event
    {
      int x, order, value, lo, hi; // order: 0 close an along-u piece, 1 query, 2 open an along-u piece
    };
    std::vector<Event> events;
    std::vector<int> ws;
    for (const InsidePiece& p : pieces)
    {
      if (p.fixedAxis == w) // along u at w = fixed
      {
        events.push_back({ p.lo, 2, p.fixed, 0, 0 });
        events.push_back({ p.hi, 0, p.fixed, 0, 0 });
        ws.push_back(p.fixed);
      }
      else if (p.fixedAxis == u) // along w at u = fixed
        events.push_back({ p.fixed, 1, 0, p.lo, p.hi });
    }
    if (ws.empty())
      return 0;
    std::sort(ws.begin(), ws.end());
    ws.erase(std::unique(ws.begin(), ws.end()), ws.end());
    auto rank = [&](int v) { return static_cast<int>(std::lower_bound(ws.begin(), ws.end(), v) - ws.begin()); };
    std::sort(events.begin(), events.end(),
      [](const Event& a, const Event& b) { return a.x != b.x ? a.x < b.x : a.order < b.order; });
    std::vector<int64_t> tree(ws.size() + 1, 0);
    auto add = [&](int i, int64_t v) {
      for (++i; i < static_cast<int>(tree.size()); i += i & -i)
        tree[i] += v;
    };
    auto prefix = [&](int i) { // sum over ranks < i
      int64_t s = 0;
      for (; i > 0; i -= i & -i)
        s += tree[i];
      return s;
    };
    int64_t crossings = 0;
    for (const Event& e : events)
    {
      if (e.order == 2)
        add(rank(e.value), 1);
      else if (e.order == 0)
        add(rank(e.value), -1);
      else
      {
        // open pieces with lo < w < hi
        const int first = static_cast<int>(std::upper_bound(ws.begin(), ws.end(), e.lo) - ws.begin());
        const int last = static_cast<int>(std::lower_bound(ws.begin(), ws.end(), e.hi) - ws.begin());
        if (last > first)
          crossings += prefix(last) - prefix(first);
      }
    }
    return crossings;
  }

  std::vector<Vec3> Coordinates(const std::vector<Point>& points) const
  {
    std::vector<Vec3> out;
    out.reserve(points.size());
    for (const Point& p : points)
      out.push_back({ this->Ranks.planes[0][p[0]], this->Ranks.planes[1][p[1]], this->Ranks.planes[2][p[2]] });
    return out;
  }

  const Polycube& Pc;
  const PlaneRanks Ranks;
  const bool KeepPolylines;
  std::unordered_map<uint64_t, int> HalfFace; // (from, to) -> the face whose loop runs from -> to
  std::unordered_map<uint64_t, int> EdgeId;   // (min, max) -> edge
  std::vector<char> OnSeparatrix;             // per edge
  std::vector<int64_t> EdgeCrossings;         // per edge: separatrices crossing its inside
  std::vector<int> FanStart;                  // per corner: its slots are FanStart[c] .. FanStart[c + 1] - 1
  std::vector<Slot> Slots;
  std::vector<char> Used;                     // per slot: a separatrix leaves or arrives by it
  std::vector<std::array<std::vector<Segment>, 3>> FaceSegments;
  std::vector<std::vector<InsidePiece>> Inside; // per face: separatrix pieces through its inside
};

} // namespace

BaseComplex ComputeBaseComplex(const Polycube& polycube, bool withSeparatrices)
{
  if (polycube.corners.empty() || polycube.faces.empty())
    throw InputError("the polycube has no corners or faces");
  return Tracer(polycube, withSeparatrices).Run();
}

int64_t LayoutPatches(const Polycube& polycube)
{
  return ComputeBaseComplex(polycube, false).numberOfPatches;
}

} // namespace polycube
