#include "Alignment/CheaperChecks.h"

#include <algorithm>
#include <optional>
#include <string>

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

std::vector<int> ConflictFromTree(const AlignmentModel& infeasible, const std::vector<int>& treeRows,
  const std::vector<char>& enabled, const std::vector<int>& candidates, const ConflictChecks& checks,
  const CheckWitnesses& witnesses, const TreeConflictSearch& search)
{
  std::vector<int> suspects;
  std::vector<std::string> named; // the other rows the proof rests on (lengths, dummies, guards)
  for (int row : treeRows)
  {
    const int p = infeasible.pairOfRow[row];
    if (p < 0)
      named.push_back(infeasible.model.rows[row].name);
    else if (enabled[p])
      suspects.push_back(p);
  }
  if (suspects.empty())
    return {};
  std::sort(suspects.begin(), suspects.end());
  suspects.erase(std::unique(suspects.begin(), suspects.end()), suspects.end());
  std::sort(named.begin(), named.end());
  std::vector<char> none = enabled;
  for (int p : candidates)
    none[p] = 0;
  CheckWitnesses relaxedWitnesses; // points of the relaxation: they answer its checks, never the full ones
  // The search asks `known` and then, without an answer, `feasible` of the same set (one thread: the
  // relaxation's checks never run side by side): the relaxation is built once for both.
  std::vector<char> builtFor;
  AlignmentModel built;
  const auto relaxation = [&](const std::vector<char>& on) -> const AlignmentModel& {
    if (on != builtFor)
    {
      built = RelaxToRows(search.build(on), named);
      builtFor = on;
    }
    return built;
  };
  ConflictChecks relaxed;
  relaxed.feasible = [&](const std::vector<char>& on) {
    const qp::Result r = search.solve(relaxation(on));
    if (r.hasSolution)
      relaxedWitnesses.Found(on, r.x);
    return r.status != qp::Status::Infeasible;
  };
  relaxed.known = [&](const std::vector<char>& on) {
    const AlignmentModel& m = relaxation(on);
    // A point of the full model holds the relaxation too.
    return relaxedWitnesses.Answer(m.model) || witnesses.Answer(m.model) ? std::optional<bool>(true) : std::nullopt;
  };
  relaxed.settled = [&]() { relaxedWitnesses.Settle(); };
  return FindMinimalConflictThrough(none, suspects, relaxed, checks);
}

} // namespace polycube
