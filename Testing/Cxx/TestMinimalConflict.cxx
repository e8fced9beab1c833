// The minimal conflict search (QuickXplain) against a plain deletion filter on random monotone systems: the
// same set, minimal, in far fewer checks; the same side by side, in fewer rounds.
#include "Alignment/MinimalConflict.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>

using namespace polycube;

namespace
{

// Infeasible exactly when the items on contain one of the conflicts: monotone, as the alignment model is.
struct ConflictSystem
{
  std::vector<std::vector<int>> conflicts;
  mutable std::atomic<int> checks{ 0 }; // called from two threads side by side
  bool Feasible(const std::vector<char>& on) const
  {
    ++this->checks;
    for (const auto& c : this->conflicts)
    {
      bool all = true;
      for (int i : c)
        all = all && on[i];
      if (all)
        return false;
    }
    return true;
  }
};

// A conflict of 1 to `largest` members among n items (a member may be drawn twice).
std::vector<int> RandomConflict(std::mt19937& random, int n, int largest)
{
  std::vector<int> members;
  const int size = 1 + static_cast<int>(random() % largest);
  for (int k = 0; k < size; ++k)
    members.push_back(static_cast<int>(random() % n));
  return members;
}

// Each candidate in turn left out when the rest stays infeasible without it: the definition the search
// must reproduce.
std::vector<int> DeletionFilter(
  std::vector<char> on, const std::vector<int>& candidates, const ConflictSystem& system)
{
  for (int p : candidates)
    on[p] = 1;
  for (int p : candidates)
  {
    on[p] = 0;
    if (system.Feasible(on))
      on[p] = 1;
  }
  std::vector<int> kept;
  for (int p : candidates)
    if (on[p])
      kept.push_back(p);
  return kept;
}

} // namespace

TEST(MinimalConflict, FindsTheDeletionFiltersSetInFewerChecks)
{
  std::mt19937 random(29);
  int compared = 0;
  long searchChecks = 0, filterChecks = 0, pairedRounds = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const int n = 1 + static_cast<int>(random() % 200);
    ConflictSystem system;
    const int conflicts = 1 + static_cast<int>(random() % 4);
    for (int c = 0; c < conflicts; ++c)
      system.conflicts.push_back(RandomConflict(random, n, 4));
    // Items outside the candidates stay on or off as the background says; candidates in a shuffled order.
    std::vector<char> background(n, 0);
    std::vector<int> candidates;
    for (int i = 0; i < n; ++i)
    {
      if (random() % 5 == 0)
        background[i] = 1;
      else
        candidates.push_back(i);
    }
    std::shuffle(candidates.begin(), candidates.end(), random);
    std::vector<char> all = background;
    for (int p : candidates)
      all[p] = 1;
    if (system.Feasible(all) || !system.Feasible(background))
      continue; // the preconditions
    ++compared;
    system.checks = 0;
    const std::vector<int> expected = DeletionFilter(background, candidates, system);
    filterChecks += system.checks;
    // The candidates' own entries of the background are ignored: pass them on.
    system.checks = 0;
    ConflictChecks checks;
    checks.feasible = [&](const std::vector<char>& on) { return system.Feasible(on); };
    const std::vector<int> found = FindMinimalConflict(all, candidates, checks);
    const int used = system.checks;
    searchChecks += used;
    ASSERT_EQ(found, expected) << "trial " << trial << ", " << n << " items";
    // Side by side: the same set, and the checks come in pairs (one settle per pair or lone check).
    int settles = 0;
    checks.sideBySide = true;
    checks.settled = [&]() { ++settles; };
    const std::vector<int> paired = FindMinimalConflict(all, candidates, checks);
    ASSERT_EQ(paired, expected) << "side by side, trial " << trial;
    EXPECT_LE(settles, used);
    pairedRounds += settles;
    // Answers known without a solve (here: every third set's, by the count of its items) change nothing.
    checks.known = [&](const std::vector<char>& on) -> std::optional<bool> {
      if (std::count(on.begin(), on.end(), 1) % 3 != 0)
        return std::nullopt;
      return system.Feasible(on);
    };
    for (const bool sideBySide : { false, true })
    {
      checks.sideBySide = sideBySide;
      ASSERT_EQ(FindMinimalConflict(all, candidates, checks), expected) << "with known answers, trial " << trial;
    }
    // Minimal: infeasible with the background, feasible without any one of its members.
    std::vector<char> on = background;
    for (int p : found)
      on[p] = 1;
    EXPECT_FALSE(system.Feasible(on));
    for (int p : found)
    {
      on[p] = 0;
      EXPECT_TRUE(system.Feasible(on)) << "candidate " << p << " is not needed";
      on[p] = 1;
    }
    const double k = static_cast<double>(found.size());
    // QuickXplain's bound: each member found costs at most two checks per halving of the candidates.
    EXPECT_LE(used, 2.0 * k * (std::ceil(std::log2(static_cast<double>(candidates.size()))) + 1.0))
      << "trial " << trial << ": " << used << " checks for " << found.size() << " of "
      << candidates.size();
  }
  EXPECT_GT(compared, 200);
  EXPECT_LT(searchChecks * 4, filterChecks) << searchChecks << " checks against the filter's " << filterChecks;
  EXPECT_LT(pairedRounds * 4, searchChecks * 3) << pairedRounds << " rounds side by side for " << searchChecks;
}

TEST(MinimalConflict, NoCandidatesNoConflict)
{
  ConflictChecks checks;
  checks.feasible = [](const std::vector<char>&) { return false; };
  EXPECT_TRUE(FindMinimalConflict({ 1, 0 }, {}, checks).empty());
}

// Through a relaxation: conflicts of the relaxed system are the full system's with items added (so what it
// finds infeasible the full system does too) or missing. The set found is a conflict of the full system,
// minimal there, among the suspects, with at most one full check per member of the relaxation's set.
TEST(MinimalConflict, ThroughARelaxationMinimalInTheFullModel)
{
  std::mt19937 random(7);
  int found = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const int n = 20 + static_cast<int>(random() % 60);
    ConflictSystem full, relaxed;
    const int conflicts = 1 + static_cast<int>(random() % 4);
    for (int c = 0; c < conflicts; ++c)
    {
      std::vector<int> members = RandomConflict(random, n, 5);
      full.conflicts.push_back(members);
      if (random() % 4 == 0)
        continue; // the relaxation lacks this one
      for (int extra = static_cast<int>(random() % 3); extra > 0; --extra)
        members.push_back(static_cast<int>(random() % n));
      relaxed.conflicts.push_back(members);
    }
    std::vector<int> suspects; // a third of the items; on even trials with a relaxed conflict among them
    for (int i = 0; i < n; ++i)
      if (random() % 3 == 0 ||
        (trial % 2 == 0 && !relaxed.conflicts.empty() &&
          std::find(relaxed.conflicts[0].begin(), relaxed.conflicts[0].end(), i) != relaxed.conflicts[0].end()))
        suspects.push_back(i);
    const std::vector<char> none(n, 0);
    ConflictChecks fullChecks, relaxedChecks;
    fullChecks.feasible = [&](const std::vector<char>& on) { return full.Feasible(on); };
    relaxedChecks.feasible = [&](const std::vector<char>& on) { return relaxed.Feasible(on); };
    if (!full.Feasible(none))
      continue; // an empty conflict (a member drawn twice does not make one): the precondition fails
    full.checks = 0;
    const std::vector<int> conflict = FindMinimalConflictThrough(none, suspects, relaxedChecks, fullChecks);
    std::vector<char> withSuspects = none;
    for (int p : suspects)
      withSuspects[p] = 1;
    if (conflict.empty())
    {
      EXPECT_TRUE(relaxed.Feasible(withSuspects)) << "trial " << trial;
      continue;
    }
    ++found;
    std::vector<char> on = none;
    for (int p : conflict)
    {
      EXPECT_TRUE(std::find(suspects.begin(), suspects.end(), p) != suspects.end()) << "trial " << trial;
      on[p] = 1;
    }
    EXPECT_FALSE(full.Feasible(on)) << "trial " << trial;
    for (int p : conflict)
    {
      on[p] = 0;
      EXPECT_TRUE(full.Feasible(on)) << "not minimal, trial " << trial;
      on[p] = 1;
    }
  }
  EXPECT_GT(found, 100);
}
