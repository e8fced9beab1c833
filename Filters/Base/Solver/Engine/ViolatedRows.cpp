#include "Solver/Engine/ViolatedRows.h"

#include <algorithm>

namespace polycube
{
namespace qp
{

void ViolatedRows::Reset(size_t total, size_t blockSize)
{
  this->BlockSize = std::max<size_t>(1, blockSize);
  this->Count = 0;
  this->Blocks.assign((total + this->BlockSize - 1) / this->BlockSize, {});
  this->Position.assign(total, -1);
  this->Scaled.assign(total, 0.0);
}

void ViolatedRows::Set(size_t k, double scaledViolation)
{
  this->Scaled[k] = scaledViolation;
  if (this->Position[k] < 0)
  {
    std::vector<size_t>& block = this->Blocks[k / this->BlockSize];
    this->Position[k] = static_cast<long>(block.size());
    block.push_back(k);
    ++this->Count;
  }
}

void ViolatedRows::Erase(size_t k)
{
  const long at = this->Position[k];
  if (at < 0)
    return;
  std::vector<size_t>& block = this->Blocks[k / this->BlockSize];
  const size_t last = block.back();
  block[at] = last;
  this->Position[last] = at;
  block.pop_back();
  this->Position[k] = -1;
  --this->Count;
}

template <class Place>
void ViolatedRows::BestIn(size_t from, size_t to, const Place& place, size_t& best) const
{
  if (from >= to)
    return;
  const size_t total = this->Total();
  for (size_t b = from / this->BlockSize; b * this->BlockSize < to; ++b)
    for (const size_t k : this->Blocks[b])
      if (k >= from && k < to &&
        (best == total || this->Scaled[k] > this->Scaled[best] ||
          (this->Scaled[k] == this->Scaled[best] && place(k) < place(best))))
        best = k;
}

size_t ViolatedRows::First() const
{
  for (const std::vector<size_t>& block : this->Blocks)
    if (!block.empty())
      return *std::min_element(block.begin(), block.end());
  return this->Total();
}

size_t ViolatedRows::Most() const
{
  size_t best = this->Total();
  this->BestIn(0, this->Total(), [](size_t k) { return k; }, best);
  return best;
}

size_t ViolatedRows::MostInFirstSegment(size_t start, size_t segment, size_t& nextStart) const
{
  // Segments of `segment` candidates in the cyclic order from `start` (the last may be shorter); a
  // segment's candidates are one or two index ranges (two when it wraps past the end).
  const size_t total = this->Total();
  auto place = [&](size_t k) { return k >= start ? k - start : k + total - start; };
  size_t best = total;
  for (size_t from = 0; from < total; from += segment)
  {
    const size_t to = std::min(from + segment, total); // places [from, to)
    const size_t a = (start + from) % total, length = to - from;
    if (a + length <= total)
      this->BestIn(a, a + length, place, best);
    else
    {
      this->BestIn(a, total, place, best);
      this->BestIn(0, a + length - total, place, best);
    }
    if (best != total)
    {
      nextStart = (start + to) % total;
      return best;
    }
  }
  nextStart = start;
  return best;
}

} // namespace qp
} // namespace polycube
