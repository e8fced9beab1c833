#include "Alignment/CheckWitnesses.h"

#include <algorithm>

namespace polycube
{

bool CheckWitnesses::Answer(const qp::Model& check) const
{
  for (const auto& x : this->Kept)
    if (check.FirstViolation(x).empty())
      return true;
  return false;
}

void CheckWitnesses::Found(const std::vector<char>& on, const std::vector<long long>& x)
{
  const std::lock_guard<std::mutex> guard(this->PendingLock);
  this->Pending.emplace_back(on, x);
}

void CheckWitnesses::Settle()
{
  const std::lock_guard<std::mutex> guard(this->PendingLock);
  std::sort(this->Pending.begin(), this->Pending.end());
  for (auto& found : this->Pending)
  {
    this->Kept.push_front(std::move(found.second));
    if (this->Kept.size() > kKept)
      this->Kept.pop_back();
  }
  this->Pending.clear();
}

} // namespace polycube
