// A minimal conflicting set of constraints (what an infeasible step must give up), found in few feasibility
// checks: each check is a whole integer solve.
#pragma once

#include <functional>
#include <optional>
#include <vector>

namespace polycube
{

// Whether the model with these items switched on (1) has a solution. Switching an item on only adds
// constraints: a feasible set stays feasible when items are switched off.
using FeasibleWith = std::function<bool(const std::vector<char>& on)>;

// How the search asks its checks.
struct ConflictChecks
{
  FeasibleWith feasible; // a solve; with sideBySide, called from two threads at once
  // Optional: an answer without a solve, or none (called from the search's thread, never side by side).
  std::function<std::optional<bool>(const std::vector<char>& on)> known;
  // Optional: called after each solve, or each pair of solves side by side, when none runs: what the checks
  // learn for later ones is best shared there, so that what later checks find does not depend on which
  // thread finished first.
  std::function<void()> settled;
  // Two solves at a time on two threads: the next check, and the one after it should the next be
  // infeasible. The same set either way, in fewer rounds.
  bool sideBySide = false;
};

// A minimal set of `candidates` (item indices) that is infeasible together with `background` (the items on
// besides the candidates; its own candidate entries are ignored): dropping any one of them makes it feasible.
// Preconditions, which the caller has checked: the background alone is feasible, with all candidates it is
// not. The set is the one a deletion filter in the candidates' order finds (each candidate in turn left out
// for good when the rest stays infeasible without it), found by Junker's QuickXplain: at most
// 2k·(⌈log2 n⌉ + 1) checks for a conflict of k among n candidates, instead of n. Empty without candidates.
std::vector<int> FindMinimalConflict(
  const std::vector<char>& background, const std::vector<int>& candidates, const ConflictChecks& checks);

// A minimal conflict among `suspects` (item indices, together with `background` as above) found through a
// relaxation first: the `relaxed` checks solve a model with fewer constraints (so a set they find infeasible
// is infeasible for `checks` too), much faster. QuickXplain on the relaxation finds a set that conflicts
// there; a deletion filter with `checks` then leaves out what the full model does not need, so the set is
// minimal for `checks`. Not necessarily the set FindMinimalConflict would find among more candidates (any
// minimal conflict among the suspects). Empty when the relaxation with every suspect is feasible: the
// suspects were a wrong guess, search otherwise.
std::vector<int> FindMinimalConflictThrough(const std::vector<char>& background, const std::vector<int>& suspects,
  const ConflictChecks& relaxed, const ConflictChecks& checks);

} // namespace polycube
