#include "Solver/ViolatedRows.h"

#include <algorithm>

namespace polycube
{
namespace qp
{

void ViolatedRows::Reset(size_t total)
{
  this->Members.clear();
  this->Position.assign(total, -1);
  this->Scaled.assign(total, 0.0);
}

void ViolatedRows::Set(size_t k, double scaledViolation)
{
  this->Scaled[k] = scaledViolation;
  if (this->Position[k] < 0)
  {
    this->Position[k] = static_cast<long>(this->Members.size());
    this->Members.push_back(k);
  }
}

void ViolatedRows::Erase(size_t k)
{
  const long at = this->Position[k];
  if (at < 0)
    return;
  const size_t last = this->Members.back();
  this->Members[at] = last;
  this->Position[last] = at;
  this->Members.pop_back();
  this->Position[k] = -1;
}

size_t ViolatedRows::First() const
{
  return *std::min_element(this->Members.begin(), this->Members.end());
}

size_t ViolatedRows::Most() const
{
  size_t best = this->Members.front();
  for (const size_t k : this->Members)
    if (this->Scaled[k] > this->Scaled[best] || (this->Scaled[k] == this->Scaled[best] && k < best))
      best = k;
  return best;
}

size_t ViolatedRows::MostInFirstSegment(size_t start, size_t segment, size_t& nextStart) const
{
  // A candidate's place in the cyclic order from `start`, and its segment.
  const size_t total = this->Total();
  auto place = [&](size_t k) { return k >= start ? k - start : k + total - start; };
  size_t best = this->Members.front();
  for (const size_t k : this->Members)
  {
    const size_t segmentK = place(k) / segment, segmentBest = place(best) / segment;
    if (segmentK != segmentBest)
    {
      if (segmentK < segmentBest)
        best = k;
      continue;
    }
    if (this->Scaled[k] > this->Scaled[best] || (this->Scaled[k] == this->Scaled[best] && place(k) < place(best)))
      best = k;
  }
  nextStart = (start + std::min((place(best) / segment + 1) * segment, total)) % total;
  return best;
}

} // namespace qp
} // namespace polycube
