#include "Alignment/MinimalConflict.h"

#include <algorithm>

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

} // namespace

std::vector<int> FindMinimalConflict(
  const std::vector<char>& background, const std::vector<int>& candidates, const FeasibleWith& feasible)
{
  if (candidates.empty())
    return {};
  std::vector<char> cleared = background;
  for (int p : candidates)
    cleared[p] = 0;
  // A deletion filter in the given order leaves the earliest candidates out where it can: QuickXplain keeps
  // the earliest of its order in, so it runs on the reverse order to find the same set.
  std::vector<int> reversed(candidates.rbegin(), candidates.rend());
  std::vector<int> conflict = QuickXplain(cleared, feasible).Run(false, reversed.data(), reversed.size());
  // In the candidates' order.
  std::vector<int> ordered;
  for (int p : candidates)
    if (std::find(conflict.begin(), conflict.end(), p) != conflict.end())
      ordered.push_back(p);
  return ordered;
}

} // namespace polycube
