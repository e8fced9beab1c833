// A minimal conflicting set of constraints (what an infeasible step must give up), found in few feasibility
// checks: each check is a whole integer solve.
#pragma once

#include <functional>
#include <vector>

namespace polycube
{

// Whether the model with these items switched on (1) has a solution. Switching an item on only adds
// constraints: a feasible set stays feasible when items are switched off.
using FeasibleWith = std::function<bool(const std::vector<char>& on)>;

// A minimal set of `candidates` (item indices) that is infeasible together with `background` (the items on
// besides the candidates; its own candidate entries are ignored): dropping any one of them makes it feasible.
// Preconditions, which the caller has checked: the background alone is feasible, with all candidates it is
// not. The set is the one a deletion filter in the candidates' order finds (each candidate in turn left out
// for good when the rest stays infeasible without it), found by Junker's QuickXplain: at most
// 2k·(⌈log2 n⌉ + 1) checks for a conflict of k among n candidates, instead of n. Empty without candidates.
std::vector<int> FindMinimalConflict(
  const std::vector<char>& background, const std::vector<int>& candidates, const FeasibleWith& feasible);

} // namespace polycube
