// How the solver searches, beyond its exactness (TestIntegerQP.cxx): presolve's common-factor rounding and
// parallel rows, the LP engine's saved state for strong branching, its incremental pricing set against a
// full scan, reliability against plain pseudo-cost branching, and the primal heuristics that improve a
// start (block descent, the tree's neighbourhood search, the sub-problems both solve), and the root's
// Gomory cuts.
#include "Solver/Search/BlockDescent.h"
#include "Solver/Engine/DualSimplex.h"
#include "Solver/Search/GomoryCuts.h"
#include "Solver/Search/IntegerQP.h"
#include "Solver/Search/Presolve.h"
#include "Solver/Search/ReducedSearch.h"
#include "Solver/Engine/ViolatedRows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <random>

using namespace polycube;
using namespace polycube::qp;

namespace
{

// Shaped like an alignment step: three "axes" of n ordered planes each (difference rows, length >= 1),
// fractional targets, attracting pairs within an axis, and coupling rows a x_i + b y_i >= r tying two axes
// of a corner (the half-space rows), all satisfied by `start`, which is far from optimal.
Model AxesModel(int n, unsigned seed, std::vector<long long>& start)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  std::uniform_int_distribution<int> coefficient(1, 8), pick(0, n - 1), axis(0, 2);
  Model m;
  start.clear();
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < n; ++i)
    {
      m.AddVariable("v" + std::to_string(a) + "_" + std::to_string(i));
      m.AddTarget(a * n + i, 1.0, 2.0 * i + jitter(rng));
      start.push_back(3 * i); // spread out: every difference row holds with room
      if (i > 0)
        m.AddRow("len" + std::to_string(a) + "_" + std::to_string(i), { { a * n + i, 1 }, { a * n + i - 1, -1 } },
          Sense::GreaterEqual, 1);
    }
  for (int p = 0; p < n; ++p)
  {
    const int a = axis(rng), i = pick(rng), j = pick(rng);
    if (i != j)
      m.AddPair(a * n + i, a * n + j, 0.5);
  }
  for (int r = 0; r < 2 * n; ++r)
  {
    const int a = axis(rng), b = (a + 1 + r % 2) % 3, i = pick(rng);
    const double ca = coefficient(rng), cb = coefficient(rng);
    const int x = a * n + i, y = b * n + i;
    // holds at the start with a slack of 2 (the start is feasible), binding near the targets
    m.AddRow("couple" + std::to_string(r), { { x, ca }, { y, cb } }, Sense::GreaterEqual,
      ca * start[x] + cb * start[y] - 2.0);
  }
  return m;
}

// A model point in the reduced, centred variables of `red`.
std::vector<double> ReducedPoint(const ReducedProblem& red, const std::vector<long long>& point)
{
  std::vector<double> x(red.n);
  for (size_t i = 0; i < point.size(); ++i)
    x[red.classOf[i]] = static_cast<double>(point[i]) - red.offsetOf[i] - red.centre[red.classOf[i]];
  return x;
}

// An AxesModel, its presolved problem and its start in the reduced, centred variables: unpacked by the
// tests as auto [start, m, red, x] = AxesCase(n, seed).
struct AxesCase
{
  std::vector<long long> start;
  Model model;
  ReducedProblem red;
  std::vector<double> x;
  AxesCase(int n, unsigned seed)
    : model(AxesModel(n, seed, this->start))
    , red(Presolve(this->model))
    , x(ReducedPoint(this->red, this->start))
  {
  }
};

} // namespace

TEST(Presolve, RowsAreDividedByTheirCoefficientsCommonFactor)
{
  // 4x + 6y >= 5 holds for the same integers as 2x + 3y >= 3 (5/2 rounded up).
  Model m;
  const int x = m.AddVariable("x"), y = m.AddVariable("y");
  m.AddTarget(x, 1.0, 0.3);
  m.AddTarget(y, 1.0, 0.3);
  m.AddRow("r", { { x, 4 }, { y, 6 } }, Sense::GreaterEqual, 5);
  m.AddRow("s", { { x, -4 }, { y, 6 } }, Sense::GreaterEqual, -7); // -2x + 3y >= ceil(-3.5) = -3
  const ReducedProblem red = Presolve(m);
  ASSERT_EQ(red.rows.size(), 2u);
  EXPECT_EQ(red.rows[0].vals, (std::vector<double>{ 2, 3 }));
  EXPECT_EQ(red.rows[1].vals, (std::vector<double>{ -2, 3 }));
  // The rows are in the centred variables: their right-hand sides moved by the centres (here 0).
  EXPECT_EQ(red.centre, (std::vector<double>{ 0, 0 }));
  EXPECT_EQ(red.rows[0].rhs, 3.0);
  EXPECT_EQ(red.rows[1].rhs, -3.0);
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal);
  EXPECT_EQ(m.FirstViolation(r.x), "");
  // The root's bound is the tighter row's. The relaxation interpolates each (v - 0.3)^2 between 0 and 1:
  // 0.09 + 0.4 v. With 2x + 3y >= 3 its minimum is at (0, 1), 0.58, the integer optimum; with 4x + 6y >= 5
  // it would be at (0, 5/6), 0.18 + 0.4 * 5/6 = 0.513.
  EXPECT_NEAR(r.rootBound, 0.58, 1e-12);
  EXPECT_NEAR(r.objective, 0.58, 1e-12);
  EXPECT_EQ(r.nodes, 1);
}

TEST(Presolve, OfParallelRowsOnlyTheTightestStays)
{
  // x - y >= 1, 2x - 2y >= 5 (x - y >= 3 once divided), x - y >= 2: one row, x - y >= 3, named after the
  // row that makes it; x + y >= 1 and -x + y >= 0 have other coefficients and stay.
  Model m;
  const int x = m.AddVariable("x"), y = m.AddVariable("y");
  m.AddTarget(x, 1.0, 0.2);
  m.AddTarget(y, 1.0, 0.4);
  m.AddRow("weak", { { x, 1 }, { y, -1 } }, Sense::GreaterEqual, 1);
  m.AddRow("sum", { { x, 1 }, { y, 1 } }, Sense::GreaterEqual, 1);
  m.AddRow("tight", { { x, 2 }, { y, -2 } }, Sense::GreaterEqual, 5);
  m.AddRow("middle", { { x, 1 }, { y, -1 } }, Sense::GreaterEqual, 2);
  m.AddRow("other", { { x, -1 }, { y, 1 } }, Sense::GreaterEqual, -8);
  const ReducedProblem red = Presolve(m);
  ASSERT_EQ(red.rows.size(), 3u);
  EXPECT_EQ(red.rows[0].name, "tight"); // in the place of the first of its kind
  EXPECT_EQ(red.rows[0].vals, (std::vector<double>{ 1, -1 }));
  EXPECT_EQ(red.rows[0].rhs + red.centre[0] - red.centre[1], 3.0);
  EXPECT_EQ(red.rows[1].name, "sum");
  EXPECT_EQ(red.rows[2].name, "other");
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal);
  EXPECT_EQ(m.FirstViolation(r.x), "");
  EXPECT_EQ(r.x[x] - r.x[y], 3);
  // A contradiction names the row that makes it, not one it makes redundant.
  m.AddRow("cap", { { x, -1 }, { y, 1 } }, Sense::GreaterEqual, -2); // x - y <= 2
  const Result contradiction = Solve(m);
  ASSERT_EQ(contradiction.status, Status::Infeasible);
  EXPECT_NE(contradiction.message.find("tight"), std::string::npos) << contradiction.message;
  EXPECT_EQ(contradiction.message.find("weak"), std::string::npos) << contradiction.message;
  EXPECT_EQ(contradiction.message.find("middle"), std::string::npos) << contradiction.message;
}

// The pricing set chooses the row a scan of every candidate in order would (DualSimplex's rules before the
// set: the first violated in Bland mode; the most violated, ties to the first; partially, the most violated
// of the first segment from the cursor that has one), ties and wrapped segments included, whatever the
// size of its blocks.
TEST(ViolatedRows, ChoosesWhatAScanInCandidateOrderChooses)
{
  std::mt19937 rng(11);
  for (int trial = 0; trial < 400; ++trial)
  {
    const size_t total = 1 + rng() % 300;
    std::vector<double> scaled(total, 0.0); // 0: satisfied
    ViolatedRows set;
    set.Reset(total, trial % 4 == 0 ? ViolatedRows::kDefaultBlockSize : 1 + rng() % 40);
    for (int change = 0; change < 3 * static_cast<int>(total); ++change)
    {
      const size_t k = rng() % total;
      if (rng() % 3 == 0)
      {
        scaled[k] = 0.0;
        set.Erase(k);
      }
      else
      {
        scaled[k] = 1.0 + static_cast<double>(rng() % 5); // few values: many ties
        set.Set(k, scaled[k]);
      }
    }
    size_t violated = 0;
    for (double v : scaled)
      violated += v > 0.0;
    ASSERT_EQ(set.Empty(), violated == 0);
    if (violated == 0)
      continue;
    size_t first = total, most = total;
    for (size_t k = 0; k < total; ++k)
      if (scaled[k] > 0.0)
      {
        first = std::min(first, k);
        if (most == total || scaled[k] > scaled[most])
          most = k;
      }
    EXPECT_EQ(set.First(), first);
    EXPECT_EQ(set.Most(), most);
    const size_t start = rng() % total, segment = 1 + rng() % total;
    size_t expected = total, expectedNext = start, next = total;
    for (size_t scanned = 0, at = start; scanned < total && expected == total;)
    {
      const size_t count = std::min(segment, total - scanned);
      for (size_t i = 0; i < count; ++i)
      {
        const size_t k = (at + i) % total;
        if (scaled[k] > 0.0 && (expected == total || scaled[k] > scaled[expected]))
          expected = k;
      }
      scanned += count;
      at = (at + count) % total;
      expectedNext = at;
    }
    EXPECT_EQ(set.MostInFirstSegment(start, segment, next), expected);
    EXPECT_EQ(next, expectedNext);
  }
}

TEST(DualSimplex, RestoreStateReturnsToTheSavedBasisAndPoint)
{
  std::vector<long long> start;
  const Model m = AxesModel(12, 3, start);
  const ReducedProblem red = Presolve(m);
  const RelaxedProblem p = BuildRelaxation(red);
  for (BasisKind kind : { BasisKind::Sparse, BasisKind::Dense })
  {
    DualSimplex lp(p, MakeBasisFactor(kind));
    std::vector<double> lower(red.n, -100.0), upper(red.n, 100.0);
    lp.SetBounds(lower, upper);
    lp.SetBasis(lp.InitialBasis());
    ASSERT_EQ(lp.Solve(100000), LPStatus::Optimal);
    const std::vector<RowRef> basis = lp.Basis();
    const Eigen::VectorXd x = lp.X();
    const double objective = lp.Objective();
    lp.SaveState();
    for (int trial = 0; trial < 5; ++trial)
    {
      std::vector<double> up = lower;
      up[trial] = std::ceil(x[trial]) + 1.0; // a child's bound, then a few pivots
      lp.SetBounds(up, upper);
      lp.Solve(3 + trial);
      lp.RestoreState();
      EXPECT_EQ(lp.Basis(), basis);
      EXPECT_NEAR((lp.X() - x).norm(), 0.0, 1e-9);
      EXPECT_NEAR(lp.Objective(), objective, 1e-9 * (1.0 + std::abs(objective)));
      // and it goes on from there: already optimal
      const long before = lp.Iterations();
      ASSERT_EQ(lp.Solve(100000), LPStatus::Optimal);
      EXPECT_EQ(lp.Iterations(), before);
    }
  }
}

TEST(IntegerQP, ReliabilityPseudoCostAndNodesWithoutBasesProveTheSameOptimum)
{
  long reliabilityNodes = 0, pseudoCostNodes = 0;
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    std::vector<long long> start;
    const Model m = AxesModel(10, seed, start);
    Options reliability, pseudoCost;
    pseudoCost.branching = Branching::PseudoCost;
    const Result a = Solve(m, reliability), b = Solve(m, pseudoCost);
    ASSERT_EQ(a.status, Status::Optimal) << "seed " << seed;
    ASSERT_EQ(b.status, Status::Optimal) << "seed " << seed;
    EXPECT_NEAR(a.objective, b.objective, 1e-9 * (1.0 + std::abs(a.objective))) << "seed " << seed;
    EXPECT_EQ(b.strongBranchings, 0);
    EXPECT_EQ(m.FirstViolation(a.x), "");
    // Open nodes without their parents' bases (past the memory for them) prove the same optimum.
    Options noBases;
    noBases.openBasisMegabytes = 0.0;
    const Result c = Solve(m, noBases);
    ASSERT_EQ(c.status, Status::Optimal) << "seed " << seed;
    EXPECT_NEAR(c.objective, a.objective, 1e-9 * (1.0 + std::abs(a.objective))) << "seed " << seed;
    reliabilityNodes += a.nodes;
    pseudoCostNodes += b.nodes;
    if (a.nodes > 1)
      EXPECT_GT(a.strongBranchings, 0) << "seed " << seed;
  }
  std::cout << "nodes: reliability " << reliabilityNodes << ", pseudo-costs " << pseudoCostNodes << "\n";
  EXPECT_GT(pseudoCostNodes, 6); // the models need branching
  EXPECT_LE(reliabilityNodes, pseudoCostNodes);
}

TEST(BlockDescent, FreeSetsHoldEveryCouplingRowAtMostOnceAndAreMaximal)
{
  std::vector<long long> start;
  const Model m = AxesModel(15, 7, start);
  const ReducedProblem red = Presolve(m);
  const std::vector<std::vector<int>> sets = FreeSets(red);
  ASSERT_GE(sets.size(), 2u);
  std::vector<int> covered(red.n, 0);
  for (const auto& set : sets)
  {
    std::vector<char> in(red.n, 0);
    for (int k : set)
      in[k] = 1, covered[k] = 1;
    for (const auto& row : red.rows)
    {
      int free = 0;
      for (int k : row.cols)
        free += in[k];
      if (!IsDifferenceRow(row))
        EXPECT_LE(free, 1) << row.name;
    }
    // maximal: every variable outside shares a coupling row with one inside
    for (int k = 0; k < red.n; ++k)
      if (!in[k])
      {
        bool blocked = false;
        for (const auto& row : red.rows)
          if (!IsDifferenceRow(row) && std::find(row.cols.begin(), row.cols.end(), k) != row.cols.end())
            for (int j : row.cols)
              blocked = blocked || (j != k && in[j]);
        EXPECT_TRUE(blocked) << "variable " << k;
      }
  }
  for (int k = 0; k < red.n; ++k)
    EXPECT_TRUE(covered[k]) << "variable " << k << " is never free";
  // Without coupling rows there is nothing to descend on.
  Model chain;
  chain.AddVariable("a");
  chain.AddVariable("b");
  chain.AddRow("d", { { 1, 1 }, { 0, -1 } }, Sense::GreaterEqual, 1);
  chain.AddTarget(0, 1.0, 0.2);
  EXPECT_TRUE(FreeSets(Presolve(chain)).empty());
}

TEST(BlockDescent, ImprovesAFeasibleStartWhichStaysFeasibleAndTheOptimumIsUnchanged)
{
  int improved = 0;
  for (unsigned seed = 11; seed <= 16; ++seed)
  {
    auto [start, m, red, x] = AxesCase(20, seed);
    ASSERT_EQ(m.FirstViolation(start), "");
    const double before = ReducedObjective(red, x);
    const SearchCounts stats = ImproveByBlocks(red, Options(), Clock::now(), x);
    EXPECT_GT(stats.solves, 0);
    EXPECT_TRUE(ReducedFeasible(red, x, red.lower, red.upper)) << "seed " << seed;
    const double after = ReducedObjective(red, x);
    EXPECT_LE(after, before);
    improved += after < before - 1e-9;
    for (double v : x)
      EXPECT_EQ(v, std::round(v));
    // The solve from the start proves the optimum found without it.
    const Result withStart = Solve(m, Options(), &start), without = Solve(m);
    ASSERT_EQ(withStart.status, Status::Optimal);
    ASSERT_EQ(without.status, Status::Optimal);
    EXPECT_TRUE(withStart.startUsed);
    EXPECT_GT(withStart.blockSolves, 0);
    EXPECT_EQ(without.blockSolves, 0);
    EXPECT_NEAR(withStart.objective, without.objective, 1e-9 * (1.0 + std::abs(without.objective)));
    EXPECT_LE(withStart.objective, m.Objective(start));
  }
  EXPECT_EQ(improved, 6); // the start is far from optimal every time
}

// The heuristics' sub-problems: with the other variables fixed, the restricted problem's objective is the
// whole one's less a constant, and its rows and bounds hold exactly where the whole problem's do.
TEST(Restrict, IsTheProblemWithTheOtherVariablesFixed)
{
  std::mt19937 rng(5);
  for (unsigned seed = 21; seed <= 24; ++seed)
  {
    auto [start, m, red, x] = AxesCase(12, seed);
    std::vector<int> free(red.n, -1);
    int n = 0;
    for (int k = 0; k < red.n; ++k)
      if (rng() % 2 == 0)
        free[k] = n++;
    ASSERT_GT(n, 0);
    const ReducedProblem part = Restrict(red, free, n, x);
    ASSERT_EQ(part.n, n);
    double offset = 0.0;
    int feasible = 0, infeasible = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
      std::vector<double> whole = x, y(n);
      for (int k = 0; k < red.n; ++k)
        if (free[k] >= 0)
          y[free[k]] = whole[k] = x[k] + static_cast<double>(static_cast<int>(rng() % 7) - 3);
      const double difference = ReducedObjective(red, whole) - ReducedObjective(part, y);
      if (trial == 0)
        offset = difference;
      EXPECT_NEAR(difference, offset, 1e-7 * (1.0 + std::abs(offset)));
      const bool holds = ReducedFeasible(red, whole, red.lower, red.upper);
      EXPECT_EQ(ReducedFeasible(part, y, part.lower, part.upper), holds) << "seed " << seed << " trial " << trial;
      (holds ? feasible : infeasible)++;
    }
    EXPECT_GT(feasible + infeasible, 0);
  }
}

// The root's neighbourhood search only ever gives a better incumbent: from a start near the optimum, with
// and without it, the search proves the same optimum.
TEST(IntegerQP, TheNeighbourhoodSearchNeverChangesTheOptimum)
{
  int searched = 0, inTheTree = 0; // models where it ran (its nodes are counted in the solve's)
  for (unsigned seed = 31; seed <= 38; ++seed)
  {
    auto [start, m, red, x] = AxesCase(16, seed);
    // A start near the optimum, not at it: the optimum with one variable held one unit away.
    const SearchOutcome optimum = SolveReduced(red, Options(), Clock::now(), &x, false);
    ASSERT_EQ(optimum.stop, Status::Optimal);
    ReducedProblem held = red;
    const int k = static_cast<int>(seed % red.n);
    held.lower[k] = held.upper[k] = optimum.incumbent[k] + 1.0;
    const SearchOutcome near = SolveReduced(held, Options(), Clock::now(), nullptr, false);
    if (near.stop != Status::Optimal || !near.haveIncumbent)
      continue; // the optimum cannot move there
    x = near.incumbent;
    const SearchOutcome with = SolveReduced(red, Options(), Clock::now(), &x, true);
    const SearchOutcome without = SolveReduced(red, Options(), Clock::now(), &x, false);
    ASSERT_EQ(with.stop, Status::Optimal);
    ASSERT_EQ(without.stop, Status::Optimal);
    ASSERT_TRUE(with.haveIncumbent && without.haveIncumbent);
    EXPECT_TRUE(ReducedFeasible(red, with.incumbent, red.lower, red.upper));
    const double a = ReducedObjective(red, with.incumbent), b = ReducedObjective(red, without.incumbent);
    EXPECT_NEAR(a, b, 1e-9 * (1.0 + std::abs(b))) << "seed " << seed;
    searched += with.counts.nodes != without.counts.nodes;
    // In the tree too (every other node here; every 500 by default): the same optimum.
    Options often;
    often.neighbourhoodInterval = 2;
    const SearchOutcome tree = SolveReduced(red, often, Clock::now(), &x, true);
    ASSERT_EQ(tree.stop, Status::Optimal);
    ASSERT_TRUE(tree.haveIncumbent);
    EXPECT_TRUE(ReducedFeasible(red, tree.incumbent, red.lower, red.upper));
    EXPECT_NEAR(ReducedObjective(red, tree.incumbent), b, 1e-9 * (1.0 + std::abs(b))) << "seed " << seed;
    EXPECT_GE(tree.counts.solves, with.counts.solves);
    inTheTree += tree.counts.solves > with.counts.solves;
  }
  EXPECT_GT(searched, 0);
  EXPECT_GT(inTheTree, 0);
}

// Branch-and-bound solves a node from whatever basis the engine holds when the node kept none (bounded
// memory): from any basis, bounds that contain an integer point of the model give a feasible LP whose
// value is at most that point's objective, and bounds that contradict a row give an infeasible one. (A
// contradiction computed through many basis updates once closed a feasible node on a 9,472-corner model;
// the engine now believes one only when its multipliers prove it over the bounds, or on a fresh
// factorization. Models this small do not drift that far, so this checks the property, not that case:
// BENCHMARKS.md, 2026-12-17, has how it was found and checked.)
TEST(DualSimplex, FromAnyBasisOnlyBoundsThatContradictARowAreInfeasible)
{
  std::mt19937 rng(3);
  for (unsigned seed = 41; seed <= 43; ++seed)
  {
    auto [start, m, red, x] = AxesCase(20, seed);
    const double value = ReducedObjective(red, x);
    const RelaxedProblem p = BuildRelaxation(red);
    for (BasisKind kind : { BasisKind::Sparse, BasisKind::Dense })
    {
      DualSimplex lp(p, MakeBasisFactor(kind));
      std::vector<double> lower(red.n), upper(red.n);
      for (int trial = 0; trial < 150; ++trial)
      {
        for (int k = 0; k < red.n; ++k)
        {
          lower[k] = std::max(red.lower[k], x[k] - static_cast<double>(rng() % 4));
          upper[k] = std::min(red.upper[k], x[k] + static_cast<double>(rng() % 4));
        }
        // Every fifth trial contradicts a difference row x_i - x_j >= r (r >= 1): x_i <= x_j fixed.
        const SparseRow* contradicted = nullptr;
        if (trial % 5 == 4)
          for (const SparseRow& row : red.rows)
            if (IsDifferenceRow(row) && row.vals[0] == 1.0 && row.rhs >= 1.0 && (rng() % 4 == 0 || !contradicted))
              contradicted = &row;
        if (contradicted)
        {
          const int i = contradicted->cols[0], j = contradicted->cols[1];
          lower[j] = upper[j] = x[j];
          upper[i] = x[j];
          lower[i] = std::min(lower[i], upper[i]);
        }
        lp.SetBounds(lower, upper);
        if (trial == 0)
          lp.SetBasis(lp.InitialBasis());
        if (contradicted)
        {
          EXPECT_EQ(lp.Solve(1000000), LPStatus::Infeasible) << "seed " << seed << " trial " << trial;
          continue;
        }
        ASSERT_EQ(lp.Solve(1000000), LPStatus::Optimal) << "seed " << seed << " trial " << trial;
        EXPECT_LE(lp.Objective() + red.constant, value + 1e-7 * (1.0 + std::abs(value)));
      }
    }
  }
}

namespace
{

// Three variables in [-3, 3] with fractional targets and coupling rows of small integer coefficients (the
// half-space rows' shape), a pair term: the relaxation is fractional and the cuts have work.
Model CouplingModel(std::mt19937& rng)
{
  std::uniform_real_distribution<double> target(-2.5, 2.5), weight(0.2, 2.0);
  std::uniform_int_distribution<int> coefficient(-8, 8), rows(1, 3), rhs(-6, 6);
  Model m;
  for (int i = 0; i < 3; ++i)
  {
    m.AddVariable("x" + std::to_string(i), -3, 3);
    m.AddTarget(i, weight(rng), target(rng));
  }
  m.AddPair(0, 1, weight(rng));
  for (int r = rows(rng); r > 0; --r)
  {
    std::vector<std::pair<int, double>> terms;
    for (int i = 0; i < 3; ++i)
      if (const int c = coefficient(rng))
        terms.push_back({ i, static_cast<double>(c) });
    if (!terms.empty())
      m.AddRow("c" + std::to_string(r), terms, rng() % 2 ? Sense::LessEqual : Sense::GreaterEqual, rhs(rng));
  }
  return m;
}

// Every integer point of red's box that holds its rows, as an LP point (each epigraph at its term's value).
std::vector<std::vector<double>> IntegerPoints(const ReducedProblem& red, const RelaxedProblem& lp)
{
  std::vector<std::vector<double>> points;
  std::vector<double> x(red.n);
  std::function<void(int)> visit = [&](int k) {
    if (k == red.n)
    {
      if (!ReducedFeasible(red, x, red.lower, red.upper))
        return;
      std::vector<double> point(lp.numColumns, 0.0);
      std::copy(x.begin(), x.end(), point.begin());
      for (const ConvexTerm& term : lp.terms)
        point[term.epigraph] = term.Value(point[term.i] - (term.j >= 0 ? point[term.j] : 0.0) + term.offset);
      points.push_back(point);
      return;
    }
    for (double v = red.lower[k]; v <= red.upper[k]; ++v)
    {
      x[k] = v;
      visit(k + 1);
    }
  };
  visit(0);
  return points;
}

double RowActivity(const SparseRow& row, const std::vector<double>& point)
{
  double lhs = 0.0;
  for (size_t k = 0; k < row.cols.size(); ++k)
    lhs += row.vals[k] * point[row.cols[k]];
  return lhs;
}

} // namespace

// A cut never removes an integer point of the box (which is what makes the tree's answer stay exact), over
// rounds of cuts on cuts; it removes the LP point it was made from; the bound rises on many models and never
// beyond the integer optimum.
TEST(GomoryCuts, EveryCutHoldsAtEveryIntegerPointAndTheBoundStaysBelowTheOptimum)
{
  std::mt19937 rng(20261217);
  int cutModels = 0, raised = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const Model m = CouplingModel(rng);
    ReducedProblem red;
    try
    {
      red = Presolve(m);
    }
    catch (const PresolveInfeasible&)
    {
      continue;
    }
    RelaxedProblem lp = BuildRelaxation(red);
    const std::vector<std::vector<double>> points = IntegerPoints(red, lp);
    if (points.empty())
      continue;
    double optimum = kInfinity;
    for (const std::vector<double>& point : points)
      optimum = std::min(optimum, ReducedObjective(red, std::vector<double>(point.begin(), point.begin() + red.n)));
    // One round by hand: the cuts cut off the LP optimum they come from.
    {
      DualSimplex engine(lp);
      engine.SetBounds(red.lower, red.upper);
      engine.SetBasis(engine.InitialBasis());
      ASSERT_EQ(engine.Solve(100000), LPStatus::Optimal) << "trial " << trial;
      const std::vector<double> at(engine.X().data(), engine.X().data() + lp.numColumns);
      for (const SparseRow& cut : GomoryCuts(lp, engine, red.lower, red.upper, kCutsPerRound))
        EXPECT_LT(RowActivity(cut, at), cut.rhs) << "trial " << trial;
    }
    const size_t modelRows = lp.rows.size();
    const RootCuts cuts = AddRootCuts(lp, red.lower, red.upper, 10, BasisKind::Sparse, 100000, {}, nullptr);
    ASSERT_EQ(cuts.cuts, static_cast<int>(lp.rows.size() - modelRows));
    cutModels += cuts.cuts > 0;
    for (size_t r = modelRows; r < lp.rows.size(); ++r)
      for (const std::vector<double>& point : points)
        EXPECT_GE(RowActivity(lp.rows[r], point), lp.rows[r].rhs - 1e-9 * (1.0 + std::abs(lp.rows[r].rhs)))
          << "trial " << trial << " " << lp.rows[r].name;
    EXPECT_LE(cuts.boundBefore, cuts.boundAfter + 1e-9) << "trial " << trial;
    EXPECT_LE(cuts.boundAfter + red.constant, optimum + 1e-9 * (1.0 + std::abs(optimum))) << "trial " << trial;
    raised += cuts.boundAfter > cuts.boundBefore + 1e-6;
  }
  EXPECT_GT(cutModels, 50);
  EXPECT_GT(raised, 50);
}

// The solver with its root cuts and without: the same optimum, and on the axes-shaped models the cuts raise
// the root bound and the tree is no larger in all.
TEST(IntegerQP, RootCutsNeverChangeTheOptimum)
{
  long withNodes = 0, withoutNodes = 0;
  int raised = 0;
  for (unsigned seed = 1; seed <= 12; ++seed)
  {
    std::vector<long long> start;
    const Model m = AxesModel(14, seed, start);
    Options without;
    without.cutRounds = 0;
    const Result a = Solve(m, Options(), &start), b = Solve(m, without, &start);
    ASSERT_EQ(a.status, Status::Optimal);
    ASSERT_EQ(b.status, Status::Optimal);
    EXPECT_NEAR(a.objective, b.objective, 1e-9 * (1.0 + std::abs(b.objective))) << "seed " << seed;
    EXPECT_EQ(m.FirstViolation(a.x), "");
    EXPECT_EQ(b.cuts, 0);
    EXPECT_EQ(b.uncutRootBound, b.rootBound);
    EXPECT_NEAR(a.uncutRootBound, b.rootBound, 1e-9 * (1.0 + std::abs(b.rootBound)));
    EXPECT_GE(a.rootBound, a.uncutRootBound - 1e-9);
    raised += a.cuts > 0 && a.rootBound > a.uncutRootBound + 1e-6;
    withNodes += a.nodes;
    withoutNodes += b.nodes;
  }
  EXPECT_GT(raised, 6);
  EXPECT_LE(withNodes, withoutNodes);
}

TEST(IntegerQP, ProgressIsReportedAndOnlyWatches)
{
  // Reported as each round of the root's cuts begins and after every node (progressSeconds 0), nodes counted
  // up one by one;
  // and the search is the same as without it (same nodes, same optimum, same solution).
  long reported = 0;
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    std::vector<long long> start;
    const Model m = AxesModel(10, seed, start);
    Options silent, watched;
    std::vector<SearchProgress> seen;
    watched.progress = [&](const SearchProgress& p) { seen.push_back(p); };
    watched.progressSeconds = 0.0;
    const Result a = Solve(m, silent), b = Solve(m, watched);
    ASSERT_EQ(b.status, Status::Optimal) << "seed " << seed;
    EXPECT_EQ(a.nodes, b.nodes) << "seed " << seed;
    EXPECT_EQ(a.objective, b.objective) << "seed " << seed;
    EXPECT_EQ(a.x, b.x) << "seed " << seed;
    // Each round of the root's cuts as it begins (numbered from 0, the cuts growing), then the tree.
    size_t rounds = 0;
    while (rounds < seen.size() && std::string(seen[rounds].stage) == "root cuts")
    {
      EXPECT_EQ(seen[rounds].cutRound, static_cast<int>(rounds));
      EXPECT_EQ(seen[rounds].nodes, 0);
      if (rounds > 0)
        EXPECT_GE(seen[rounds].cuts, seen[rounds - 1].cuts);
      ++rounds;
    }
    EXPECT_GE(rounds, 1u) << "seed " << seed;
    for (size_t k = rounds; k < seen.size(); ++k)
    {
      EXPECT_EQ(std::string(seen[k].stage), "tree");
      EXPECT_EQ(seen[k].nodes, static_cast<long>(k - rounds) + 1) << "seed " << seed;
      EXPECT_GE(seen[k].open, 0);
      EXPECT_GE(seen[k].seconds, seen[k - 1].seconds);
    }
    EXPECT_LE(static_cast<long>(seen.size() - rounds), b.nodes);
    reported += static_cast<long>(seen.size() - rounds);
  }
  EXPECT_GT(reported, 6); // the models branch, so the tree reported
}
