// Gomory mixed-integer cuts from an optimal basis of the relaxation (LPEngine.h). Apart from the half-space
// rows, which tie a corner's three axes together, the alignment model's relaxation is integral; those rows
// make the root bound low (figures: BENCHMARKS.md, "Root cuts"). A cut from the tableau row of a
// fractional coordinate holds at every integer point within the bounds the basis was solved with.
#pragma once

#include "Solver/Search/IntegerQP.h"
#include "Solver/Engine/LPEngine.h"

#include <functional>
#include <vector>

namespace polycube
{
namespace qp
{

// Cuts per round at most (the most fractional coordinates first).
constexpr int kCutsPerRound = 200;

// Cuts x violates (at least by a relative kMinCutEfficacy), from the most fractional coordinates of the
// engine's optimal point, at most maxCuts; valid within [lower, upper] (the engine's bounds). A row of
// `problem` counts as integral when its coefficients and right-hand side are integers on coordinates only.
std::vector<SparseRow> GomoryCuts(const RelaxedProblem& problem, const LPEngine& engine,
  const std::vector<double>& lower, const std::vector<double>& upper, int maxCuts);

// What the root's rounds of cuts did.
struct RootCuts
{
  int rounds = 0, cuts = 0;
  double boundBefore = -kInfinity, boundAfter = -kInfinity; // the root LP's value before and after (c^T x)
  std::vector<RowRef> basis; // the last round's optimal basis (empty when the LP did not solve)
  long lpIterations = 0;
};

// Up to `rounds` rounds at the root of `lp` within [lower, upper]: each solves the LP (from the previous
// round's basis; adding rows keeps it dual feasible) and appends the GomoryCuts of its optimum to lp.rows
// (named gomory_x<column>, origin -1). Stops early when a round raises the bound by less than a relative
// 1e-5, or `stop` says so. `known`, when given, is a solution (coordinates): a cut it violates can only come
// from rounding, and is dropped. `beginRound`, when given, is told each round as it begins (its number from
// 0 and the cuts so far): a long root is not silent.
RootCuts AddRootCuts(RelaxedProblem& lp, const std::vector<double>& lower, const std::vector<double>& upper,
  int rounds, BasisKind basis, long iterationLimit, const std::function<bool()>& stop,
  const std::vector<double>* known, const std::function<void(int round, int cuts)>& beginRound = nullptr);

} // namespace qp
} // namespace polycube
