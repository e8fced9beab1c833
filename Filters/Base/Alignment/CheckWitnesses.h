// The integer points of the latest feasible checks of which attempts conflict (the variables are the same in
// every check of a step: corners and dummies): a check whose rows one of them satisfies needs no solve.
#pragma once

#include "Solver/Model/QPModel.h"

#include <deque>
#include <mutex>
#include <utility>
#include <vector>

namespace polycube
{

class CheckWitnesses
{
public:
  // Some kept point satisfies every bound and row of `check`. Safe while checks run side by side (the
  // points change only in Settle).
  bool Answer(const qp::Model& check) const;
  // A feasible check's point (`on`: its attempts), kept once the checks running have settled; safe from
  // any thread.
  void Found(const std::vector<char>& on, const std::vector<long long>& x);
  // Called when no check runs: the points found since join the kept ones in the order of their checks'
  // sets, so which later checks are answered does not depend on which thread finished first.
  void Settle();

private:
  static constexpr size_t kKept = 8;
  std::deque<std::vector<long long>> Kept; // newest first
  std::vector<std::pair<std::vector<char>, std::vector<long long>>> Pending;
  std::mutex PendingLock;
};

} // namespace polycube
