// The dual simplex's pricing set: the candidate rows (explicit rows, bounds, one secant per term, numbered
// 0 .. total-1 in RowRef order) that the current point violates, each with its scaled violation. A pivot
// moves x in a few dozen coordinates out of thousands, so the engine re-evaluates only the candidates
// those coordinates touch and keeps this set up to date, instead of scanning every row each iteration.
// The choice rules reproduce a scan in candidate order exactly (same row chosen, ties included), so the
// simplex takes the same path as a full scan would.
#pragma once

#include <cstddef>
#include <vector>

namespace polycube
{
namespace qp
{

class ViolatedRows
{
public:
  void Reset(size_t total); // none violated
  size_t Total() const { return this->Position.size(); }
  void Set(size_t k, double scaledViolation); // k violated by this much
  void Erase(size_t k);                       // k satisfied
  bool Empty() const { return this->Members.empty(); }

  // Bland's rule: the first violated candidate.
  size_t First() const;
  // The most violated, ties to the first.
  size_t Most() const;
  // Partial pricing: the candidates from `start` on (cyclically) in segments of `segment`; the most
  // violated of the first segment that has one, ties to the first in that order. `nextStart` is where the
  // segment after it begins. Not empty.
  size_t MostInFirstSegment(size_t start, size_t segment, size_t& nextStart) const;

private:
  std::vector<size_t> Members;  // the violated candidates, in no particular order
  std::vector<long> Position;   // per candidate: its index in Members, -1 when satisfied
  std::vector<double> Scaled;   // per candidate: its scaled violation while a member
};

} // namespace qp
} // namespace polycube
