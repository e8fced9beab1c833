// Limited-memory BFGS with a backtracking (Armijo) line search, for the smooth energies of the untanglers
// (Common/FoldoverEnergy). `problem.Energy(x, &gradient)` returns the energy at x and, when the pointer is not
// null, writes its gradient (same size as x).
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
    // The trials' energies alone, the gradient at the one accepted: the untanglers' barriers send the full step
    // back ten times an iteration on average (polycube-eval's B43 hex mesh: 4,424 trials in 414 iterations),
    // and a gradient costs as much again as its energy.
    double step = 1.0, trialEnergy = 0.0;
    bool accepted = false;
    for (int k = 0; k < 40 && !accepted; ++k, step *= 0.5)
    {
      for (size_t i = 0; i < n; ++i)
        trial[i] = x[i] + step * direction[i];
      trialEnergy = problem.Energy(trial, nullptr);
      accepted = trialEnergy <= energy + 1e-4 * step * slope;
    }
    if (!accepted)
      return;
    problem.Energy(trial, &trialGradient); // the same energy: each term is computed alike with or without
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

} // namespace polycube
