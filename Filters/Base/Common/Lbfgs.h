// Limited-memory BFGS with a backtracking (Armijo) line search, for the smooth energies of the untanglers
// (Map/Untangle, Volume/HexUntangle). `problem.Energy(x, &gradient)` returns the energy at x and, when the
// pointer is not null, writes its gradient (same size as x).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace polycube
{

inline double DotProduct(const std::vector<double>& a, const std::vector<double>& b)
{
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    s += a[i] * b[i];
  return s;
}

// Moves `x` downhill for at most `iterations` steps, keeping the last `memory` steps' curvature; stops early
// when a step no longer lowers the energy by a relative 1e-12 or no descent is left.
template <class Problem>
void MinimizeLbfgs(const Problem& problem, std::vector<double>& x, int iterations, int memory = 8)
{
  const size_t n = x.size();
  std::vector<double> g(n), direction(n), trial(n), trialGradient(n);
  std::vector<std::vector<double>> sHistory, yHistory;
  std::vector<double> rho;
  double energy = problem.Energy(x, &g);
  for (int it = 0; it < iterations; ++it)
  {
    direction = g;
    std::vector<double> alpha(sHistory.size());
    for (int i = static_cast<int>(sHistory.size()) - 1; i >= 0; --i)
    {
      alpha[i] = rho[i] * DotProduct(sHistory[i], direction);
      for (size_t k = 0; k < n; ++k)
        direction[k] -= alpha[i] * yHistory[i][k];
    }
    if (!sHistory.empty())
    {
      const double scale = DotProduct(sHistory.back(), yHistory.back()) / DotProduct(yHistory.back(), yHistory.back());
      for (double& d : direction)
        d *= scale;
    }
    for (size_t i = 0; i < sHistory.size(); ++i)
    {
      const double beta = rho[i] * DotProduct(yHistory[i], direction);
      for (size_t k = 0; k < n; ++k)
        direction[k] += (alpha[i] - beta) * sHistory[i][k];
    }
    for (double& d : direction)
      d = -d;
    double slope = DotProduct(direction, g);
    if (!(slope < 0)) // no descent along the quasi-Newton step: start again from steepest descent
    {
      for (size_t k = 0; k < n; ++k)
        direction[k] = -g[k];
      slope = -DotProduct(g, g);
      sHistory.clear();
      yHistory.clear();
      rho.clear();
    }
    if (slope > -1e-30)
      return;
    double step = 1.0, trialEnergy = 0.0;
    bool accepted = false;
    for (int k = 0; k < 40 && !accepted; ++k, step *= 0.5)
    {
      for (size_t i = 0; i < n; ++i)
        trial[i] = x[i] + step * direction[i];
      trialEnergy = problem.Energy(trial, &trialGradient);
      accepted = trialEnergy <= energy + 1e-4 * step * slope;
    }
    if (!accepted)
      return;
    std::vector<double> s(n), y(n);
    for (size_t i = 0; i < n; ++i)
    {
      s[i] = trial[i] - x[i];
      y[i] = trialGradient[i] - g[i];
    }
    const double sy = DotProduct(s, y);
    if (sy > 1e-300)
    {
      if (static_cast<int>(sHistory.size()) == memory)
      {
        sHistory.erase(sHistory.begin());
        yHistory.erase(yHistory.begin());
        rho.erase(rho.begin());
      }
      sHistory.push_back(s);
      yHistory.push_back(y);
      rho.push_back(1.0 / sy);
    }
    const double change = energy - trialEnergy;
    x.swap(trial);
    g.swap(trialGradient);
    energy = trialEnergy;
    if (change <= 1e-12 * std::abs(energy))
      return;
  }
}

// Garanzha et al.'s schedule for the regularisation eps of the foldover-free energy, after a round that took
// the energy from `before` to `after` and left `least` as the smallest det J: returns the next eps.
inline double NextFoldoverEps(double eps, double before, double after, double least)
{
  const double sigma = std::max(1.0 - after / before, 0.1);
  const double mu = (1.0 - sigma) * 0.5 * (least + std::sqrt(eps * eps + least * least));
  return least < mu ? 2.0 * std::sqrt(mu * (mu - least)) : 1e-10;
}

// The eps to start from: tiny when nothing is folded, else a fraction of the worst det J.
inline double FirstFoldoverEps(double least)
{
  return least > 0 ? 1e-10 : std::sqrt(1e-12 + 0.04 * least * least);
}

struct FoldoverRounds
{
  int rounds = 0;      // rounds run
  double least = 0.0;  // the smallest det J at the end (> 0: nothing folded)
};

// Garanzha et al.'s rounds: minimise at the current eps (`iterations` L-BFGS steps), then take the next eps,
// until nothing is folded and a round lowers the energy by less than a relative `settled`, or `rounds` ran, or
// (stallRounds > 0) the smallest det J, still folded, has not improved on its best since the first round for
// `stallRounds` rounds (the first rounds may fold more on the way: the harmonic start is no measure). `problem`:
// Energy(x, gradient), MinDet(x) and a member eps; `beforeRound(round, least)` runs before every round but the
// first, with the smallest det J so far.
template <class Problem, class BeforeRound>
FoldoverRounds RunFoldoverRounds(Problem& problem, std::vector<double>& x, int rounds, int iterations,
  int stallRounds, BeforeRound beforeRound, double settled = 1e-5)
{
  FoldoverRounds result;
  result.least = problem.MinDet(x);
  problem.eps = FirstFoldoverEps(result.least);
  double best = 0.0;
  int bestRound = 1;
  for (int round = 1; round <= rounds; ++round)
  {
    result.rounds = round;
    if (round > 1)
      beforeRound(round, result.least);
    const double before = problem.Energy(x, nullptr);
    MinimizeLbfgs(problem, x, iterations);
    const double after = problem.Energy(x, nullptr);
    result.least = problem.MinDet(x);
    problem.eps = NextFoldoverEps(problem.eps, before, after, result.least);
    if (result.least > 0 && std::abs(before - after) <= settled * std::abs(after))
      break;
    if (round == 1 || result.least > best)
    {
      best = result.least;
      bestRound = round;
    }
    if (stallRounds > 0 && result.least <= 0 && round - bestRound >= stallRounds)
      break;
  }
  return result;
}

} // namespace polycube
