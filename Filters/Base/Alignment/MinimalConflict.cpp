#include "Alignment/MinimalConflict.h"

#include <algorithm>
#include <cstddef>
#include <exception>
#include <map>
#include <optional>
#include <thread>

namespace polycube
{
namespace
{

// QuickXplain (U. Junker, AAAI 2004) over candidates in preference order: the earlier a candidate, the
// sooner it joins the background, so the conflict found uses the earliest candidates it can.
class QuickXplain
{
public:
  QuickXplain(const std::vector<char>& background, const FeasibleWith& feasible)
    : On(background)
    , Feasible(feasible)
  {
  }

  // The conflict's members among c[0..n), the background being On; `backgroundGrew`: On gained items since
  // the caller last knew it infeasible-with-the-rest, so it may be infeasible by itself (nothing needed here).
  std::vector<int> Run(bool backgroundGrew, const int* c, size_t n)
  {
    if (backgroundGrew && !this->Feasible(this->On))
      return {};
    if (n == 1)
      return { c[0] };
    const size_t half = n / 2;
    this->SwitchOn(c, c + half, 1);
    std::vector<int> second = this->Run(true, c + half, n - half);
    this->SwitchOn(c, c + half, 0);
    this->SwitchOn(second.data(), second.data() + second.size(), 1);
    std::vector<int> first = this->Run(!second.empty(), c, half);
    this->SwitchOn(second.data(), second.data() + second.size(), 0);
    first.insert(first.end(), second.begin(), second.end());
    return first;
  }

private:
  void SwitchOn(const int* begin, const int* end, char value)
  {
    for (const int* p = begin; p != end; ++p)
      this->On[*p] = value;
  }

  std::vector<char> On;
  const FeasibleWith& Feasible;
};

// A check's answer: the one known without a solve, else the solve's (and then the checks settle).
bool Ask(const ConflictChecks& checks, const std::vector<char>& on)
{
  if (checks.known)
    if (const std::optional<bool> answer = checks.known(on))
      return *answer;
  const bool answer = checks.feasible(on);
  if (checks.settled)
    checks.settled();
  return answer;
}

// Thrown by a replay at the first check it has no answer for: the check the search needs next.
struct Unanswered
{
  std::vector<char> on;
};

// The search replayed on the answers known so far (each check's answer depends on its set only, so a replay
// asks the same checks in the same order); the conflict, or Unanswered at the first check not known.
std::vector<int> Replay(const std::map<std::vector<char>, bool>& known, const std::vector<char>& cleared,
  const std::vector<int>& order)
{
  const FeasibleWith lookup = [&](const std::vector<char>& on) {
    const auto it = known.find(on);
    if (it == known.end())
      throw Unanswered{ on };
    return it->second;
  };
  return QuickXplain(cleared, lookup).Run(false, order.data(), order.size());
}

} // namespace

std::vector<int> FindMinimalConflict(
  const std::vector<char>& background, const std::vector<int>& candidates, const ConflictChecks& checks)
{
  if (candidates.empty())
    return {};
  std::vector<char> cleared = background;
  for (int p : candidates)
    cleared[p] = 0;
  auto settle = [&]() {
    if (checks.settled)
      checks.settled();
  };
  // A deletion filter in the given order leaves the earliest candidates out where it can: QuickXplain keeps
  // the earliest of its order in, so it runs on the reverse order to find the same set.
  const std::vector<int> reversed(candidates.rbegin(), candidates.rend());
  std::vector<int> conflict;
  if (!checks.sideBySide)
  {
    const FeasibleWith one = [&](const std::vector<char>& on) { return Ask(checks, on); };
    conflict = QuickXplain(cleared, one).Run(false, reversed.data(), reversed.size());
  }
  else
  {
    // Side by side: the check the search needs next, and the one it would need after it if that one were
    // infeasible (found by replaying with that answer assumed), on a second thread. Every answer is a
    // true one, so the conflict is the one-thread search's.
    std::map<std::vector<char>, bool> known;
    while (true)
    {
      std::vector<char> next;
      try
      {
        conflict = Replay(known, cleared, reversed);
        break;
      }
      catch (const Unanswered& u)
      {
        next = u.on;
      }
      if (checks.known)
        if (const std::optional<bool> answer = checks.known(next))
        {
          known[next] = *answer;
          continue;
        }
      std::optional<std::vector<char>> after;
      known[next] = false;
      try
      {
        Replay(known, cleared, reversed);
      }
      catch (const Unanswered& u)
      {
        after = u.on;
      }
      known.erase(next);
      if (after && checks.known)
        if (const std::optional<bool> answer = checks.known(*after))
        {
          known[*after] = *answer; // then the replay looks further ahead
          continue;
        }
      if (!after)
      {
        known[next] = checks.feasible(next);
        settle();
        continue;
      }
      bool afterFeasible = false;
      std::exception_ptr afterFailure;
      std::thread second([&]() {
        try
        {
          afterFeasible = checks.feasible(*after);
        }
        catch (...)
        {
          afterFailure = std::current_exception();
        }
      });
      bool nextFeasible = false;
      std::exception_ptr nextFailure;
      try
      {
        nextFeasible = checks.feasible(next);
      }
      catch (...)
      {
        nextFailure = std::current_exception();
      }
      second.join();
      if (nextFailure)
        std::rethrow_exception(nextFailure);
      if (afterFailure)
        std::rethrow_exception(afterFailure);
      settle();
      known[next] = nextFeasible;
      known[*after] = afterFeasible;
    }
  }
  // In the candidates' order.
  std::vector<int> ordered;
  for (int p : candidates)
    if (std::find(conflict.begin(), conflict.end(), p) != conflict.end())
      ordered.push_back(p);
  return ordered;
}

std::vector<int> FindMinimalConflictThrough(const std::vector<char>& background, const std::vector<int>& suspects,
  const ConflictChecks& relaxed, const ConflictChecks& checks)
{
  if (suspects.empty())
    return {};
  std::vector<char> cleared = background;
  for (int p : suspects)
    cleared[p] = 0;
  std::vector<char> on = cleared;
  for (int p : suspects)
    on[p] = 1;
  if (Ask(relaxed, on))
    return {};
  std::vector<int> conflict = FindMinimalConflict(background, suspects, relaxed);
  // Infeasible in the relaxation, so in the full model; each member the full model does without goes.
  for (size_t i = 0; i < conflict.size() && conflict.size() > 1;)
  {
    std::vector<char> without = cleared;
    for (size_t j = 0; j < conflict.size(); ++j)
      without[conflict[j]] = j != i ? 1 : 0;
    if (Ask(checks, without))
      ++i; // needed
    else
      conflict.erase(conflict.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return conflict;
}

} // namespace polycube
