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
  // None violated. The candidates are kept in blocks of `blockSize` consecutive indices, so that partial
  // pricing looks only at the blocks of the segments it searches, not at every violated candidate.
  void Reset(size_t total, size_t blockSize = kDefaultBlockSize);
  size_t Total() const { return this->Position.size(); }
  void Set(size_t k, double scaledViolation); // k violated by this much
  void Erase(size_t k);                       // k satisfied
  bool Empty() const { return this->Count == 0; }

  // Bland's rule: the first violated candidate.
  size_t First() const;
  // The most violated, ties to the first.
  size_t Most() const;
  // Partial pricing: the candidates from `start` on (cyclically) in segments of `segment`; the most
  // violated of the first segment that has one, ties to the first in that order. `nextStart` is where the
  // segment after it begins. Not empty.
  size_t MostInFirstSegment(size_t start, size_t segment, size_t& nextStart) const;

  static constexpr size_t kDefaultBlockSize = 512;

private:
  // The violated candidates among [from, to) (to <= Total()): the best of them by the scaled violation,
  // ties to the first in the order `place`; `best` stays when none beats it (Total() when none yet).
  template <class Place>
  void BestIn(size_t from, size_t to, const Place& place, size_t& best) const;

  size_t BlockSize = kDefaultBlockSize;
  size_t Count = 0;
  std::vector<std::vector<size_t>> Blocks; // per block: its violated candidates, in no particular order
  std::vector<long> Position;   // per candidate: its index in its block's list, -1 when satisfied
  std::vector<double> Scaled;   // per candidate: its scaled violation while violated
};

} // namespace qp
} // namespace polycube
