#include "Candidates/PlaneGuards.h"

#include "Common/Error.h"
#include "Polycube/FaceRows.h"
#include "Polycube/PlaneRanks.h"

#include <algorithm>
#include <cstdint>
#include <set>
#include <unordered_set>

namespace polycube
{

namespace
{

// A face's closed projection, row by row in doubled ranks: row 2j+1 is the open interval between w-planes j
// and j+1, row 2j the plane j itself; position 2i is u-plane i, 2i+1 the open interval after it.
struct RowSpan
{
  int row, lo, hi; // doubled u positions lo..hi, inclusive
};

std::vector<RowSpan> ClosedProjection(const Polycube& pc, const PlaneRanks& ranks, int face, int u, int w)
{
  std::vector<RowSpan> spans;
  ForEachFaceRow(pc, face, ranks.corner, u, w, [&](int64_t j, int64_t u0, int64_t u1) {
    // the open row and its closure on the two w-planes around it
    for (int64_t row : { 2 * j, 2 * j + 1, 2 * j + 2 })
      spans.push_back({ static_cast<int>(row), static_cast<int>(2 * u0), static_cast<int>(2 * u1) });
  });
  return spans;
}

} // namespace

std::vector<PlaneGuard> ComputePlaneGuards(const Polycube& pc)
{
  const PlaneRanks ranks = RankPlanes(pc);
  std::vector<PlaneGuard> guards;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    // Per doubled row, the faces' closed spans there.
    struct Item
    {
      int face, lo, hi;
    };
    std::vector<std::vector<Item>> rows(2 * ranks.planes[w].size() + 1);
    for (size_t f = 0; f < pc.faces.size(); ++f)
      if (LabelAxis(pc.faces[f].label) == axis)
        for (const RowSpan& s : ClosedProjection(pc, ranks, static_cast<int>(f), u, w))
          rows[s.row].push_back({ static_cast<int>(f), s.lo, s.hi });
    std::unordered_set<uint64_t> seen;
    auto position = [&](int doubled, int a) {
      const auto& p = ranks.planes[a];
      return doubled % 2 == 0 ? p[doubled / 2] : 0.5 * (p[doubled / 2] + p[doubled / 2 + 1]);
    };
    for (size_t r = 0; r < rows.size(); ++r)
    {
      auto& items = rows[r];
      if (items.size() < 2)
        continue;
      // Sweep along u: faces enter at lo and leave after hi; the active ones, ordered by coordinate, are the
      // faces the axis line meets there, and every pair that becomes consecutive faces each other.
      struct Event
      {
        int x;
        bool enter;
        int face;
      };
      std::vector<Event> events;
      for (const Item& it : items)
      {
        events.push_back({ it.lo, true, it.face });
        events.push_back({ it.hi, false, it.face });
      }
      std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
        return a.x != b.x ? a.x < b.x : (a.enter != b.enter ? a.enter : a.face < b.face);
      });
      auto byCoordinate = [&](int a, int b) {
        const double ca = pc.faces[a].coordinate, cb = pc.faces[b].coordinate;
        return ca != cb ? ca < cb : a < b;
      };
      std::multiset<int, decltype(byCoordinate)> active(byCoordinate);
      std::vector<int> count(pc.faces.size(), 0);
      auto record = [&](int lower, int upper, int x) {
        if (pc.faces[lower].coordinate == pc.faces[upper].coordinate)
          return; // one plane already (faces that touch at a point)
        const uint64_t key = (static_cast<uint64_t>(lower) << 32) | static_cast<uint32_t>(upper);
        if (!seen.insert(key).second)
          return;
        PlaneGuard g;
        g.axis = axis;
        g.faces[0] = lower;
        g.faces[1] = upper;
        g.point[axis] = pc.faces[lower].coordinate;
        g.point[u] = position(x, u);
        g.point[w] = position(static_cast<int>(r), w);
        guards.push_back(g);
      };
      // Events in batches of one position: every face entering there is in the active set before pairs are
      // recorded (a pair recorded mid-batch could be split by a face entering at the same position); every
      // face leaving after it is out before the pairs it leaves behind are recorded.
      for (size_t i = 0; i < events.size();)
      {
        const int x = events[i].x;
        std::vector<int> entered, left;
        for (; i < events.size() && events[i].x == x && events[i].enter; ++i)
          if (count[events[i].face]++ == 0) // not the same face again (two spans of it in this row)
          {
            active.insert(events[i].face);
            entered.push_back(events[i].face);
          }
        for (int f : entered)
        {
          const auto it = active.find(f);
          if (it != active.begin())
            record(*std::prev(it), f, x);
          if (std::next(it) != active.end())
            record(f, *std::next(it), x);
        }
        for (; i < events.size() && events[i].x == x && !events[i].enter; ++i)
          if (--count[events[i].face] == 0)
          {
            active.erase(events[i].face);
            left.push_back(events[i].face);
          }
        for (int f : left)
        {
          const auto after = active.lower_bound(f); // where f was: its neighbours now meet
          if (after != active.begin() && after != active.end())
            record(*std::prev(after), *after, x + 1);
        }
      }
    }
  }
  std::sort(guards.begin(), guards.end(), [](const PlaneGuard& a, const PlaneGuard& b) {
    if (a.axis != b.axis)
      return a.axis < b.axis;
    return a.faces[0] != b.faces[0] ? a.faces[0] < b.faces[0] : a.faces[1] < b.faces[1];
  });
  return guards;
}

} // namespace polycube
