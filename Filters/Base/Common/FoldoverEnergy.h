// The foldover-free energy of Garanzha et al. 2021, shared by the untanglers (the map's triangles in
// Map/Untangle, the hex mesh's boundary quads in Volume/BoundaryRelax, its hexahedra's corners in
// Volume/HexUntangle): one element's term and the rounds of its eps schedule.
#pragma once

#include "Common/Lbfgs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace polycube
{

constexpr double kFoldoverAreaWeight = 1.0 / 128.0; // theta: the paper's balance of shape against area

// One element's term, J its map from the target shape in `Dimension` (2 or 3) dimensions, |J|^2 = `frob`,
// det J = `det`, at regularisation `eps`, times its `weight`:
//   weight [(1 - theta) |J|^2 / chi^(2 / Dimension) + theta (det^2 + 1) / chi],  chi = (det + sqrt(eps^2 + det^2)) / 2,
// with the pieces its gradient is made of (each untangler differentiates through its own unknowns).
struct FoldoverTerm
{
  double chi, chiPrime;  // chi and d chi / d det
  double shapeScale;     // chi^(2 / Dimension)
  double shape, area;    // |J|^2 / chi^(2 / Dimension) and (det^2 + 1) / chi
  double energy;
};

// The cube root by three Halley steps from the exponent divided by three (within 4 units in the last place of
// std::cbrt, twice as fast: the hex untangling spent a sixth of its time in std::cbrt; BENCHMARKS.md);
// std::cbrt outside [1e-100, 1e100], where the steps' cubes would leave the doubles.
inline double CubeRoot(double x)
{
  if (!(x >= 1e-100 && x <= 1e100))
    return std::cbrt(x);
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int step = 0; step < 3; ++step)
  {
    const double cube = y * y * y;
    y *= (cube + 2.0 * x) / (2.0 * cube + x);
  }
  return y;
}

template <int Dimension>
FoldoverTerm FoldoverEnergy(double frob, double det, double eps, double weight)
{
  static_assert(Dimension == 2 || Dimension == 3, "triangles and quads, or hexahedron corners");
  FoldoverTerm t;
  const double root = std::sqrt(eps * eps + det * det);
  t.chi = 0.5 * (det + root);
  t.chiPrime = 0.5 * (1.0 + det / root);
  t.shapeScale = Dimension == 2 ? t.chi : CubeRoot(t.chi * t.chi);
  t.shape = frob / t.shapeScale;
  t.area = (det * det + 1.0) / t.chi;
  t.energy = weight * ((1.0 - kFoldoverAreaWeight) * t.shape + kFoldoverAreaWeight * t.area);
  return t;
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
// first, with the smallest det J so far. `shapingIterations` (> 0): the L-BFGS steps of a round that starts
// with nothing folded, instead of `iterations`. `foldedRounds` (> rounds): past `rounds`, rounds go on while
// something is still folded and the stall rule has not stopped them, up to `foldedRounds` in all; the first
// round past `rounds` that leaves nothing folded is the last.
template <class Problem, class BeforeRound>
FoldoverRounds RunFoldoverRounds(Problem& problem, std::vector<double>& x, int rounds, int iterations,
  int stallRounds, BeforeRound beforeRound, double settled = 1e-5, int shapingIterations = 0,
  int foldedRounds = 0)
{
  FoldoverRounds result;
  result.least = problem.MinDet(x);
  problem.eps = FirstFoldoverEps(result.least);
  double best = 0.0;
  int bestRound = 1;
  const int most = std::max(rounds, foldedRounds);
  for (int round = 1; round <= most && (round <= rounds || result.least <= 0); ++round)
  {
    result.rounds = round;
    if (round > 1)
      beforeRound(round, result.least);
    const double before = problem.Energy(x, nullptr);
    MinimizeLbfgs(problem, x, result.least > 0 && shapingIterations > 0 ? shapingIterations : iterations);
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
