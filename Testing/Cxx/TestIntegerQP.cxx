// The exact integer QP solver: brute-force enumeration on random small models, the edge cases, the LP
// format round trip, limits and determinism.
#include "Solver/Engine/DualSimplex.h"
#include "Common/Random.h"
#include "Common/Error.h"
#include "Solver/Search/IntegerQP.h"
#include "Solver/Format/LPFormat.h"
#include "Solver/Engine/SparseLU.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <cstdlib>
#include <random>

using namespace polycube;
using namespace polycube::qp;

namespace
{

struct BruteForce
{
  bool feasible = false;
  double best = kInfinity;
  std::vector<long long> first; // the first feasible point in enumeration order (usually not optimal)
};

// Enumerates every integer point of the box [lo, hi]^n.
BruteForce Enumerate(const Model& m, int lo, int hi)
{
  BruteForce r;
  const size_t n = m.variables.size();
  std::vector<long long> x(n, lo);
  std::function<void(size_t)> visit = [&](size_t k) {
    if (k == n)
    {
      if (m.FirstViolation(x).empty())
      {
        if (!r.feasible)
          r.first = x;
        r.feasible = true;
        r.best = std::min(r.best, m.Objective(x));
      }
      return;
    }
    for (long long v = lo; v <= hi; ++v)
    {
      x[k] = v;
      visit(k + 1);
    }
  };
  visit(0);
  return r;
}

Model RandomModel(std::mt19937& rng, int n, int box)
{
  std::uniform_int_distribution<int> coin(0, 9), small(-3, 3), var(0, n - 1);
  std::uniform_real_distribution<double> real(-box, box), weight(0.05, 2.0);
  Model m;
  for (int i = 0; i < n; ++i)
  {
    m.AddVariable("x" + std::to_string(i), -box, box);
    if (coin(rng) < 8)
      m.AddTarget(i, weight(rng), real(rng));
    if (coin(rng) < 2)
      m.variables[i].linear += real(rng) * 0.5;
  }
  const int pairs = n;
  for (int p = 0; p < pairs; ++p)
  {
    const int i = var(rng), j = var(rng);
    if (i != j && coin(rng) < 6)
      m.AddPair(i, j, weight(rng));
  }
  const int rows = 1 + coin(rng) % 4;
  for (int r = 0; r < rows; ++r)
  {
    const int kind = coin(rng);
    const int i = var(rng), j = var(rng);
    if (kind < 4 && i != j) // difference row
      m.AddRow("d" + std::to_string(r), { { j, 1.0 }, { i, -1.0 } }, Sense::GreaterEqual, small(rng));
    else if (kind < 5 && i != j) // equality
      m.AddRow("e" + std::to_string(r), { { i, 1.0 }, { j, -1.0 } }, Sense::Equal, 0.0);
    else // a coupling row with small integer coefficients
    {
      std::vector<std::pair<int, double>> terms;
      for (int k = 0; k < n; ++k)
        if (coin(rng) < 5)
          terms.push_back({ k, static_cast<double>(small(rng)) });
      if (terms.empty())
        terms.push_back({ i, 1.0 });
      m.AddRow("c" + std::to_string(r), terms, coin(rng) < 5 ? Sense::LessEqual : Sense::GreaterEqual,
        small(rng) * 2.0);
    }
  }
  m.constant = real(rng);
  return m;
}

// n coupled variables with fractional targets: more than one node is needed.
Model CoupledModel(int n)
{
  std::mt19937 rng(5);
  Model m;
  std::uniform_real_distribution<double> t(-3, 3);
  for (int i = 0; i < n; ++i)
  {
    m.AddVariable("x" + std::to_string(i), -10, 10);
    m.AddTarget(i, 1.0, t(rng) + 0.5);
  }
  for (int r = 0; r < n; ++r)
    m.AddRow("c" + std::to_string(r), { { r, 3 }, { (r + 1) % n, 2 }, { (r + 7) % n, -2 } }, Sense::LessEqual, 1);
  return m;
}

} // namespace

TEST(IntegerQP, MatchesBruteForceOnRandomModels)
{
  std::mt19937 rng(20261212);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 600; ++trial)
  {
    const int n = 1 + trial % 4;
    const int box = 3;
    const Model m = RandomModel(rng, n, box);
    const BruteForce expected = Enumerate(m, -box, box);
    (expected.feasible ? feasible : infeasible) += 1;
    // The solver's basis and branching, the first basis, plain pseudo-cost branching, and open nodes that
    // keep no basis (as past the memory for bases: each starts from the engine's current basis).
    for (int configuration = 0; configuration < 4; ++configuration)
    {
      Options options;
      options.basis = configuration == 1 ? BasisKind::Dense : BasisKind::Sparse;
      options.branching = configuration == 2 ? Branching::PseudoCost : Branching::Reliability;
      if (configuration == 3)
        options.openBasisMegabytes = 0.0;
      const Result r = Solve(m, options);
      if (!expected.feasible)
      {
        EXPECT_EQ(r.status, Status::Infeasible) << "trial " << trial << "\n" << WriteLP(m);
        continue;
      }
      ASSERT_EQ(r.status, Status::Optimal) << "trial " << trial << " " << r.message << "\n" << WriteLP(m);
      EXPECT_NEAR(r.objective, expected.best, 1e-9 * std::max(1.0, std::abs(expected.best)))
        << "trial " << trial << "\n" << WriteLP(m);
      EXPECT_LE(r.gap, 1e-9) << "trial " << trial << " configuration " << configuration << " bound " << r.bound << " objective " << r.objective;
      EXPECT_LE(r.bound, r.objective + 1e-12);
      EXPECT_EQ(m.FirstViolation(r.x), "");
    }
  }
  EXPECT_GT(feasible, 300);
  EXPECT_GT(infeasible, 10);
}

TEST(IntegerQP, AStartingPointIsUsedWhenFeasibleAndNeverChangesTheOptimum)
{
  std::mt19937 rng(20261216);
  int used = 0, ignored = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const int n = 1 + trial % 4;
    const Model m = RandomModel(rng, n, 3);
    const BruteForce expected = Enumerate(m, -3, 3);
    if (!expected.feasible)
      continue;
    std::vector<long long> infeasible = expected.first;
    infeasible[0] = 100; // beyond the variable's bound
    for (const std::vector<long long>* start : { &expected.first, static_cast<const std::vector<long long>*>(&infeasible) })
    {
      const Result r = Solve(m, Options(), start);
      ASSERT_EQ(r.status, Status::Optimal) << "trial " << trial << "\n" << WriteLP(m);
      EXPECT_NEAR(r.objective, expected.best, 1e-9 * std::max(1.0, std::abs(expected.best))) << "trial " << trial;
      EXPECT_EQ(r.startUsed, start == &expected.first) << "trial " << trial;
      (r.startUsed ? used : ignored) += 1;
    }
  }
  EXPECT_GT(used, 100);
  EXPECT_GT(ignored, 100);
}

TEST(IntegerQP, AStartingPointGivesASolutionAtAnyLimit)
{
  // The start is all zeros.
  const int n = 30;
  const Model m = CoupledModel(n);
  const std::vector<long long> zeros(n, 0);
  ASSERT_EQ(m.FirstViolation(zeros), "");
  Options limited;
  limited.maxNodes = 1;
  const Result r = Solve(m, limited, &zeros);
  const Result full = Solve(m);
  ASSERT_EQ(full.status, Status::Optimal);
  ASSERT_TRUE(r.hasSolution);
  EXPECT_TRUE(r.startUsed);
  EXPECT_LE(r.objective, m.Objective(zeros) + 1e-12);
  EXPECT_GE(r.objective, full.objective - 1e-9);
  EXPECT_LE(r.bound, full.objective + 1e-9);
  if (r.status != Status::Optimal)
  {
    EXPECT_EQ(r.status, Status::NodeLimit);
    EXPECT_GE(r.gap, 0.0);
  }
}

TEST(IntegerQP, PositiveCycleIsInfeasibleWithTheCycleNamed)
{
  Model m;
  const int x = m.AddVariable("x"), y = m.AddVariable("y"), z = m.AddVariable("z");
  m.AddTarget(x, 1, 0);
  m.AddRow("xy", { { y, 1 }, { x, -1 } }, Sense::GreaterEqual, 1);
  m.AddRow("yz", { { z, 1 }, { y, -1 } }, Sense::GreaterEqual, 1);
  m.AddRow("zx", { { x, 1 }, { z, -1 } }, Sense::GreaterEqual, -1);
  const Result r = Solve(m);
  EXPECT_EQ(r.status, Status::Infeasible);
  EXPECT_NE(r.message.find("cycle"), std::string::npos) << r.message;
  for (const char* name : { "xy", "yz", "zx" })
    EXPECT_NE(r.message.find(name), std::string::npos) << r.message;
}

TEST(IntegerQP, EqualityContradictingALengthRow)
{
  Model m;
  const int a = m.AddVariable("a"), b = m.AddVariable("b"), c = m.AddVariable("c");
  m.AddTarget(a, 1, 0.3);
  m.AddRow("aligned_ab", { { a, 1 }, { b, -1 } }, Sense::Equal, 0);
  m.AddRow("aligned_bc", { { b, 1 }, { c, -1 } }, Sense::Equal, 0);
  m.AddRow("edge_length", { { c, 1 }, { a, -1 } }, Sense::GreaterEqual, 1);
  const Result r = Solve(m);
  EXPECT_EQ(r.status, Status::Infeasible);
  EXPECT_NE(r.message.find("edge_length"), std::string::npos) << r.message;
}

TEST(IntegerQP, UnboundedLookingButBounded)
{
  // Free variables, no bounds at all: the squares keep the optimum finite.
  Model m;
  for (int i = 0; i < 6; ++i)
    m.AddVariable("x" + std::to_string(i));
  for (int i = 0; i < 6; ++i)
    m.AddTarget(i, 0.1, 1000.4 + i * 0.5);
  for (int i = 0; i + 1 < 6; ++i)
    m.AddRow("step" + std::to_string(i), { { i + 1, 1 }, { i, -1 } }, Sense::GreaterEqual, 3);
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal) << r.message;
  for (int i = 0; i + 1 < 6; ++i)
    EXPECT_GE(r.x[i + 1] - r.x[i], 3);
  EXPECT_NEAR(r.x[0], 995, 2);
}

TEST(IntegerQP, ReallyUnbounded)
{
  Model m;
  const int x = m.AddVariable("x", 0);
  m.variables[x].linear = -1.0; // min -x with x >= 0
  const Result r = Solve(m);
  EXPECT_EQ(r.status, Status::Unbounded);
}

TEST(IntegerQP, AllFixedAndEmpty)
{
  Model m;
  m.AddVariable("a", 3, 3);
  m.AddVariable("b", -2, -2);
  m.AddTarget(0, 2.0, 1.0);
  m.AddPair(0, 1, 0.5);
  m.constant = 1.5;
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal);
  EXPECT_DOUBLE_EQ(r.objective, 2.0 * 4 + 0.5 * 25 + 1.5); // 2 (3 - 1)^2 + 0.5 (3 + 2)^2 + 1.5
  Model empty;
  empty.constant = 7.0;
  const Result e = Solve(empty);
  ASSERT_EQ(e.status, Status::Optimal);
  EXPECT_DOUBLE_EQ(e.objective, 7.0);
}

TEST(IntegerQP, HugeCoordinates)
{
  Model m;
  const int x = m.AddVariable("x"), y = m.AddVariable("y");
  m.AddTarget(x, 1, 3.0e8 + 0.3);
  m.AddTarget(y, 1, 3.0e8 + 0.6);
  m.AddRow("gap", { { y, 1 }, { x, -1 } }, Sense::GreaterEqual, 2);
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal) << r.message;
  EXPECT_EQ(r.x[1] - r.x[0], 2);
  EXPECT_EQ(r.x[0], 300000000 - 1); // (x, y) = (3e8 - 1, 3e8 + 1): 1.69 + 0.16 beats 0.09 + 1.96
  EXPECT_NEAR(r.objective, 1.85, 1e-6);
  EXPECT_LE(r.gap, 1e-9);
}

TEST(IntegerQP, LongCyclicChainOfDifferences)
{
  // x0 < x1 < ... < x199 (each step >= 1) and x0 >= x199 - 199: the cycle is tight, forcing unit steps.
  const int n = 200;
  Model m;
  for (int i = 0; i < n; ++i)
  {
    m.AddVariable("x" + std::to_string(i));
    m.AddTarget(i, 1.0, 0.37 * i);
  }
  for (int i = 0; i + 1 < n; ++i)
    m.AddRow("s" + std::to_string(i), { { i + 1, 1 }, { i, -1 } }, Sense::GreaterEqual, 1);
  m.AddRow("close", { { 0, 1 }, { n - 1, -1 } }, Sense::GreaterEqual, -(n - 1));
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal) << r.message;
  for (int i = 0; i + 1 < n; ++i)
    EXPECT_EQ(r.x[i + 1] - r.x[i], 1);
  EXPECT_EQ(r.nodes, 1) << "a network matrix: the root relaxation is integral";
}

TEST(IntegerQP, StrictRowsBecomeExactIntegerRows)
{
  Model m;
  const int x = m.AddVariable("x"), y = m.AddVariable("y");
  m.AddTarget(x, 1, 2.0);
  m.AddTarget(y, 1, 2.0);
  // 0.5 x + 0.25 y < 1.5  ->  2 x + y < 6  ->  2 x + y <= 5
  m.AddStrictRow("half", { { x, 0.5 }, { y, 0.25 } }, true, 1.5);
  ASSERT_EQ(m.rows.back().sense, Sense::LessEqual);
  EXPECT_EQ(m.rows.back().rhs, 5.0);
  EXPECT_EQ(m.rows.back().terms[0].second, 2.0);
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal);
  EXPECT_LE(2 * r.x[0] + r.x[1], 5);
  // > with an integer right-hand side: x + y > 3 -> x + y >= 4
  Model g;
  g.AddVariable("x");
  g.AddStrictRow("gt", { { 0, 1.0 } }, false, 3.0);
  EXPECT_EQ(g.rows.back().rhs, 4.0);
}

TEST(IntegerQP, CouplingRowsNeedBranchingAndStayExact)
{
  // Three variables pulled to 0.5 and a row 2x + 2y + 2z <= 1 (so x + y + z <= 0 for integers).
  Model m;
  for (int i = 0; i < 3; ++i)
  {
    m.AddVariable("v" + std::to_string(i), -5, 5);
    m.AddTarget(i, 1.0 + i, 0.5);
  }
  m.AddRow("plane", { { 0, 2 }, { 1, 2 }, { 2, 2 } }, Sense::LessEqual, 1);
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal);
  const BruteForce b = Enumerate(m, -5, 5);
  EXPECT_NEAR(r.objective, b.best, 1e-12);
}

TEST(IntegerQP, NodeLimitIsReportedAsNotProven)
{
  const int n = 30;
  const Model m = CoupledModel(n);
  Options limited;
  limited.maxNodes = 2;
  const Result r = Solve(m, limited);
  if (r.nodes >= 2 && r.status != Status::Optimal)
  {
    EXPECT_EQ(r.status, Status::NodeLimit);
    EXPECT_FALSE(r.Proven());
    if (r.hasSolution)
      EXPECT_GE(r.gap, 0.0);
  }
  const Result full = Solve(m);
  ASSERT_EQ(full.status, Status::Optimal);
  if (r.hasSolution)
    EXPECT_GE(r.objective, full.objective - 1e-9);
  EXPECT_LE(r.bound, full.objective + 1e-9);
}

TEST(IntegerQP, DeterministicAndRoundTripsThroughLPFormat)
{
  std::mt19937 rng(77);
  for (int trial = 0; trial < 50; ++trial)
  {
    const Model m = RandomModel(rng, 4, 4);
    if (std::getenv("POLYCUBE_DUMP_LP"))
      WriteLPFile(m, "/tmp/roundtrip_" + std::to_string(trial) + ".lp");
    const Result a = Solve(m);
    const Result b = Solve(m);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.x, b.x);
    const Model back = ParseLP(WriteLP(m, "round trip"), "roundtrip.lp");
    const Result c = Solve(back);
    EXPECT_EQ(c.status, a.status) << WriteLP(m);
    if (a.status == Status::Optimal)
    {
      EXPECT_NEAR(c.objective, a.objective, 1e-9 * std::max(1.0, std::abs(a.objective))) << WriteLP(m);
      EXPECT_EQ(c.x.size(), a.x.size()); // the writer's __constant reads back as the constant
    }
  }
}

TEST(IntegerQP, LPReaderErrors)
{
  auto error = [](const std::string& text) {
    try
    {
      ParseLP(text, "m.lp");
    }
    catch (const InputError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("Maximize\n obj: x\nEnd\n").find("maximization"), std::string::npos);
  EXPECT_NE(error("Minimize\n obj: x\nEnd\n").find("continuous"), std::string::npos);
  EXPECT_NE(error("Minimize\n obj: [ 2 x * y ] / 2\nGenerals\n x y\nEnd\n").find("positive coefficient"), std::string::npos);
  EXPECT_NE(error("Minimize\n obj: [ x ^ 2 ]\nEnd\n").find("/ 2"), std::string::npos);
  EXPECT_NE(error("Minimize\n obj: x\nSubject To\n c: x >= y\nEnd\n").find("m.lp:4: expected a finite right-hand side in row c"),
    std::string::npos);
  EXPECT_NE(error("garbage").find("expected 'Minimize'"), std::string::npos);
  // Default LP bounds are [0, inf): x is pushed to 0, not to its target -2.
  const Model m = ParseLP("Minimize\n obj: [ 2 x ^ 2 ] / 2 + 4 x\nGenerals\n x\nEnd\n", "m.lp");
  const Result r = Solve(m);
  ASSERT_EQ(r.status, Status::Optimal);
  EXPECT_EQ(r.x[0], 0);
}

TEST(IntegerQP, InvalidModels)
{
  Model m;
  m.AddVariable("x");
  m.variables[0].quadratic = -1;
  EXPECT_THROW(Solve(m), InputError);
  Model p;
  p.AddVariable("a");
  p.AddVariable("b");
  p.AddPair(0, 1, -2);
  EXPECT_THROW(Solve(p), InputError);
}

TEST(DualSimplex, SingularBasisRestartsFromTheBoundBasis)
{
  // min (x0 - 3)^2 + (x1 - x0 - 1)^2 over x in [0, 10]^2 with x0 + x1 >= 2: optimum x = (3, 4).
  using namespace polycube::qp;
  RelaxedProblem p;
  p.numCoordinates = 2;
  p.numColumns = 4;
  p.cost = { 0.0, 0.0, 1.0, 1.0 };
  p.rows.push_back({ { 0, 1 }, { 1.0, 1.0 }, 2.0, "sum" });
  ConvexTerm a; // (x0 - 3)^2 = x0^2 - 6 x0 + 9: W 1, b -6 on v = x0 (the constant does not matter)
  a.i = 0;
  a.W = 1.0;
  a.b = -6.0;
  a.epigraph = 2;
  ConvexTerm b; // (x1 - x0 - 1)^2 on v = x1 - x0 - 1
  b.i = 1;
  b.j = 0;
  b.offset = -1.0;
  b.W = 1.0;
  b.epigraph = 3;
  p.terms = { a, b };
  for (BasisKind kind : { BasisKind::Sparse, BasisKind::Dense })
  {
    DualSimplex lp(p, MakeBasisFactor(kind));
    lp.SetBounds({ 0.0, 0.0 }, { 10.0, 10.0 });
    // A singular basis: the same bound row twice. It must not be used (non-finite values), but replaced.
    std::vector<RowRef> singular = lp.InitialBasis();
    singular[1] = singular[0];
    lp.SetBasis(singular);
    EXPECT_EQ(lp.Basis(), lp.InitialBasis());
    ASSERT_EQ(lp.Solve(1000), LPStatus::Optimal);
    EXPECT_NEAR(lp.X()[0], 3.0, 1e-9);
    EXPECT_NEAR(lp.X()[1], 4.0, 1e-9);
  }
}

TEST(LPFormat, TheWritersConstantReadsBackAsTheConstant)
{
  // Found by the LP reader's fuzz harness: "__constant" was read as a variable, so every write-read round
  // trip added one. Now the text is a fixed point and the objective keeps its constant.
  polycube::qp::Model m;
  const int x = m.AddVariable("x", -4, 4);
  m.variables[x].quadratic = 1.0;
  m.variables[x].linear = -2.0;
  m.constant = 7.5;
  m.AddRow("r", { { x, 1.0 } }, polycube::qp::Sense::GreaterEqual, -1.0);
  const std::string once = polycube::qp::WriteLP(m);
  const polycube::qp::Model read = polycube::qp::ParseLP(once, "once.lp");
  ASSERT_EQ(read.variables.size(), 1u);
  EXPECT_DOUBLE_EQ(read.constant, 7.5);
  EXPECT_EQ(polycube::qp::WriteLP(read), once);
  EXPECT_DOUBLE_EQ(read.Objective({ 1 }), m.Objective({ 1 }));
  // A user's own "__constant" that is not the writer's (not fixed to 1) stays a variable.
  const polycube::qp::Model own = polycube::qp::ParseLP(
    "Minimize\n obj: 1 __constant\nSubject To\n r: __constant >= 0\nBounds\n 0 <= __constant <= 3\n"
    "Generals\n __constant\nEnd\n", "own.lp");
  EXPECT_EQ(own.variables.size(), 1u);
}

TEST(DualSimplex, StopsInsideOneLPWhenAskedAndResumes)
{
  // 30 independent terms (x_i - 50)^2 from the bound basis at x = 0: many pivots. A time limit reached
  // inside one large LP must stop it (LPStatus::Stopped), not run to the end.
  using namespace polycube::qp;
  RelaxedProblem p;
  p.numCoordinates = 30;
  p.numColumns = 60;
  p.cost.assign(30, 0.0);
  for (int i = 0; i < 30; ++i)
  {
    ConvexTerm t;
    t.i = i;
    t.W = 1.0;
    t.b = -100.0;
    t.epigraph = 30 + i;
    p.terms.push_back(t);
    p.cost.push_back(1.0);
  }
  for (BasisKind kind : { BasisKind::Sparse, BasisKind::Dense })
  {
    DualSimplex lp(p, MakeBasisFactor(kind));
    lp.SetBounds(std::vector<double>(30, 0.0), std::vector<double>(30, 100.0));
    lp.SetBasis(lp.InitialBasis());
    int asked = 0;
    EXPECT_EQ(lp.Solve(100000, [&] { return ++asked >= 2; }), LPStatus::Stopped);
    EXPECT_EQ(asked, 2);
    ASSERT_EQ(lp.Solve(100000), LPStatus::Optimal);
    for (int i = 0; i < 30; ++i)
      EXPECT_NEAR(lp.X()[i], 50.0, 1e-9);
  }
}

namespace
{
// A chain of variables pulled to alternating targets, neighbours tied: 2n - 1 LP columns.
Model AlternatingChain(int n)
{
  Model m;
  for (int i = 0; i < n; ++i)
  {
    m.AddVariable("x" + std::to_string(i), -100, 100);
    m.AddTarget(i, 1.0, (i % 2) ? 3.5 : -2.5);
    if (i > 0)
      m.AddPair(i - 1, i, 0.5);
  }
  return m;
}

// The matrix given by its rows ((column, value) pairs, repeated entries summed), as SparseLU::Factor reads it.
Eigen::MatrixXd DenseOfRows(const std::vector<std::vector<std::pair<int, double>>>& rows)
{
  const int n = static_cast<int>(rows.size());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < n; ++r)
    for (const auto& [c, v] : rows[r])
      dense(r, c) += v;
  return dense;
}
} // namespace

TEST(IntegerQP, ADenseBasisTooLargeIsRefusedWithAReasonAndTheSparseOneSolves)
{
  // 7000 variables: 20,999 LP columns, past kMaxDenseLPColumns. Forced dense, the solver says so at once
  // instead of allocating a 3.3 GB inverse (the automatic basis is sparse there; benchmarks/ solve it).
  Options dense;
  dense.basis = BasisKind::Dense;
  try
  {
    Solve(AlternatingChain(7000), dense);
    FAIL() << "expected the size limit";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("too large for a dense LP basis"), std::string::npos) << e.what();
  }
  // A chain of the same kind at a size a unit test affords: proven, and the optimum is the dense basis's.
#ifdef POLYCUBE_SANITIZED_BUILD
  const int n = 60;
#else
  const int n = 250;
#endif
  Options sparse;
  sparse.basis = BasisKind::Sparse;
  const Result a = Solve(AlternatingChain(n), sparse), b = Solve(AlternatingChain(n), dense);
  ASSERT_EQ(a.status, Status::Optimal) << a.message;
  ASSERT_EQ(b.status, Status::Optimal) << b.message;
  EXPECT_EQ(a.lpColumns, 3 * n - 1);
  EXPECT_NEAR(a.objective, b.objective, 1e-9 * std::abs(b.objective));
}

// The sparse basis (LU and product-form row etas) solves as the dense inverse does, through row
// replacements and refactorizations.
TEST(BasisFactor, SparseAgreesWithTheDenseInverseThroughRowReplacements)
{
  const int n = 60;
  SplitMix64 rng{ 7 };
  std::vector<std::vector<std::pair<int, double>>> rows(n);
  for (int r = 0; r < n; ++r)
  {
    rows[r].emplace_back(r, 2.0 + rng.Uniform()); // diagonally dominant: regular
    for (int k = 0; k < 2; ++k)
      rows[r].emplace_back(static_cast<int>(rng.Uniform() * n) % n, 0.5 * rng.Uniform() - 0.25);
  }
  DenseBasisInverse dense;
  SparseBasisFactor sparse;
  ASSERT_TRUE(dense.Factor(n, rows));
  ASSERT_TRUE(sparse.Factor(n, rows));
  for (int pivot = 0; pivot < 250; ++pivot)
  {
    Eigen::VectorXd h(n);
    for (int i = 0; i < n; ++i)
      h[i] = rng.Uniform() - 0.5;
    ASSERT_LT((dense.Solve(h) - sparse.Solve(h)).norm(), 1e-9 * (1.0 + dense.Solve(h).norm())) << pivot;
    ASSERT_LT((dense.SolveTransposed(h) - sparse.SolveTransposed(h)).norm(), 1e-9 * (1.0 + dense.SolveTransposed(h).norm()));
    // The sparse-vector solves (what the simplex iterates with) through the same etas: B^-1 e_r, B^-T e_r.
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, pivot % n);
    SparseVector unit = Listed(e), transposedUnit = Listed(e);
    sparse.Solve(unit);
    sparse.SolveTransposed(transposedUnit);
    ASSERT_LT((unit.values - dense.Solve(e)).norm(), 1e-9 * (1.0 + unit.values.norm())) << pivot;
    ASSERT_LT((transposedUnit.values - dense.SolveTransposed(e)).norm(), 1e-9 * (1.0 + transposedUnit.values.norm()))
      << pivot;
    // Replace a row by a new sparse one with a safe pivot, as the simplex does: w = B^-T g.
    const int r = static_cast<int>(rng.Uniform() * n) % n;
    std::vector<int> cols{ r, static_cast<int>(rng.Uniform() * n) % n };
    std::vector<double> vals{ 3.0, rng.Uniform() - 0.5 };
    SparseVector w, wDense;
    w.Resize(n);
    for (size_t k = 0; k < cols.size(); ++k)
      w.Add(cols[k], vals[k]);
    wDense = w;
    sparse.SolveTransposed(w);
    dense.SolveTransposed(wDense);
    ASSERT_LT((w.values - wDense.values).norm(), 1e-9 * (1.0 + w.values.norm()));
    if (std::abs(w.values[r]) < 1e-3)
      continue;
    dense.ReplaceRow(r, wDense);
    sparse.ReplaceRow(r, w);
    rows[r].clear();
    for (size_t k = 0; k < cols.size(); ++k)
      rows[r].emplace_back(cols[k], vals[k]);
    if (sparse.WantsRefactor(pivot % 100 + 1) || pivot % 37 == 36)
      ASSERT_TRUE(sparse.Factor(n, rows));
  }
}

// The basis LU solves exactly what a dense LU of the same matrix solves, on matrices shaped like simplex
// bases (bound rows, difference rows, three-term rows, rows in any order so that pivoting is needed, repeated
// entries summed), and reports singular ones (a repeated row, a dependent row, an empty column).
TEST(SparseLU, SolvesBasisShapedMatricesAndRefusesSingularOnes)
{
  SplitMix64 rng{ 19 };
  for (int trial = 0; trial < 60; ++trial)
  {
    const int n = 1 + trial % 40;
    std::vector<std::vector<std::pair<int, double>>> rows(n);
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i)
      order[i] = i;
    for (int i = n - 1; i > 0; --i)
      std::swap(order[i], order[static_cast<int>(rng.Uniform() * (i + 1)) % (i + 1)]);
    for (int r = 0; r < n; ++r)
    {
      // A triangular pattern through `order`, so the matrix is regular; rows placed in shuffled order.
      const int c = order[r];
      const int kind = static_cast<int>(rng.Uniform() * 3) % 3;
      rows[r].emplace_back(c, kind == 0 ? 1.0 : 1.0 + 4.0 * rng.Uniform());
      if (kind >= 1 && r > 0)
        rows[r].emplace_back(order[static_cast<int>(rng.Uniform() * r) % r], -1.0);
      if (kind == 2 && r > 1)
      {
        rows[r].emplace_back(order[static_cast<int>(rng.Uniform() * r) % r], 7.0 * rng.Uniform() - 3.0);
        rows[r].emplace_back(c, 0.5); // a repeated entry: summed
      }
    }
    const Eigen::MatrixXd dense = DenseOfRows(rows);
    SparseLU lu;
    ASSERT_TRUE(lu.Factor(n, rows)) << trial;
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i)
      b[i] = i % 3 == 0 ? 0.0 : rng.Uniform() - 0.5; // zeros too: the solves skip them
    SparseVector x = Listed(b), y = Listed(b); // dense: the solves sweep the triangles
    lu.Solve(x);
    lu.SolveTransposed(y);
    EXPECT_LT((dense * x.values - b).norm(), 1e-10 * (1.0 + b.norm())) << trial;
    EXPECT_LT((dense.transpose() * y.values - b).norm(), 1e-10 * (1.0 + b.norm())) << trial;
    // On sparse vectors (one or two nonzeros, as the simplex's are): the same solution, nonzeros listed.
    for (const bool transposed : { false, true })
    {
      SparseVector v;
      v.Resize(n);
      v.Add(trial % n, 1.0);
      v.Add((7 * trial + 3) % n, -0.5);
      const Eigen::VectorXd rhs = v.values;
      transposed ? lu.SolveTransposed(v) : lu.Solve(v);
      const Eigen::VectorXd residual = (transposed ? Eigen::MatrixXd(dense.transpose()) : dense) * v.values - rhs;
      EXPECT_LT(residual.norm(), 1e-10 * (1.0 + rhs.norm())) << trial << (transposed ? " transposed" : "");
      for (int i = 0; i < n; ++i)
        EXPECT_TRUE(v.values[i] == 0.0 || v.listed[i]) << trial << " index " << i << " nonzero but not listed";
    }
    if (n < 3)
      continue;
    auto singular = rows;
    singular[1] = singular[0]; // a repeated row
    EXPECT_FALSE(lu.Factor(n, singular)) << trial;
    singular = rows;
    singular[2] = rows[0]; // row 2 = row 0 + row 1: dependent
    singular[2].insert(singular[2].end(), rows[1].begin(), rows[1].end());
    EXPECT_FALSE(lu.Factor(n, singular)) << trial;
    singular = rows;
    const int emptied = order[0];
    for (auto& row : singular)
      for (auto& [c, v] : row)
        if (c == emptied)
          v = 0.0; // an empty column
    EXPECT_FALSE(lu.Factor(n, singular)) << trial;
  }
}

// A basis shaped like the alignment LP's (mostly triangular) factors with little fill; a row whose only
// entry is too small beside its column's other entries does not pivot there (the solves stay exact).
TEST(SparseLU, BasisShapedFactorsFillLittleAndSmallPivotsAreAvoided)
{
  auto check = [](const std::vector<std::vector<std::pair<int, double>>>& rows, const char* what) {
    const int n = static_cast<int>(rows.size());
    const Eigen::MatrixXd dense = DenseOfRows(rows);
    SparseLU lu;
    EXPECT_TRUE(lu.Factor(n, rows)) << what;
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    SparseVector x = Listed(b), y = Listed(b);
    lu.Solve(x);
    lu.SolveTransposed(y);
    EXPECT_LT((dense * x.values - b).norm(), 1e-12 * b.norm()) << what;
    EXPECT_LT((dense.transpose() * y.values - b).norm(), 1e-12 * b.norm()) << what;
    return lu.NonZeros();
  };
  // Shaped like the alignment LP's basis: epigraph columns t_k, each in one secant row t_k - s (x_i - x_j)
  // (column singletons), bound rows x_i (row singletons), and difference rows among the x (the nucleus).
  const int xs = 6, terms = 5;
  std::vector<std::vector<std::pair<int, double>>> rows;
  for (int k = 0; k < terms; ++k)
    rows.push_back({ { xs + k, 1.0 }, { k % xs, -(k + 1.0) }, { (k + 2) % xs, k + 1.0 } });
  rows.push_back({ { 0, 1.0 } });               // x0 at a bound
  rows.push_back({ { 1, -1.0 } });              // x1 at a bound
  rows.push_back({ { 2, 1.0 }, { 1, -1.0 } });  // with x1 fixed: a singleton then
  rows.push_back({ { 3, 1.0 }, { 4, -1.0 } });  // the nucleus: x3, x4, x5 in a cycle of differences
  rows.push_back({ { 4, 2.0 }, { 5, -1.0 } });
  rows.push_back({ { 5, 1.0 }, { 3, -1.0 } });
  long entries = 0;
  for (const auto& row : rows)
    entries += static_cast<long>(row.size());
  // A fill-free factorization has exactly the entries of the matrix; the 3 x 3 nucleus may fill 1.
  EXPECT_LE(check(rows, "basis-shaped"), entries + 1);
  // The row 0.001 x0 is the sparsest candidate for x0, but its pivot is too small beside the other rows'
  // entries there (1), so another row pivots.
  check({ { { 0, 0.001 } }, { { 0, 1.0 }, { 1, 1.0 }, { 2, 1.0 } }, { { 0, 1.0 }, { 1, 1.0 }, { 2, 2.0 } } },
    "small singleton");
}

// Every small model of this file's brute-force sweep gives the same optimum on both bases.
TEST(BasisFactor, DenseAndSparseSolveTheSameModels)
{
  for (int n : { 3, 10, 40 })
  {
    const Model m = AlternatingChain(n);
    Options dense, sparse;
    dense.basis = BasisKind::Dense;
    sparse.basis = BasisKind::Sparse;
    const Result a = Solve(m, dense), b = Solve(m, sparse);
    ASSERT_EQ(a.status, Status::Optimal);
    ASSERT_EQ(b.status, Status::Optimal);
    EXPECT_NEAR(a.objective, b.objective, 1e-9 * (1.0 + std::abs(a.objective)));
  }
}

TEST(LPFormat, NamesThatReadAsNumbersOrKeywordsAreRenamed)
{
  // Found by the LP reader's fuzz harness: a variable called "inf" was written as is and read back as
  // infinity. Any name a reader would take for a number or a section keyword gets a "v_" prefix.
  polycube::qp::Model m;
  for (const char* name : { "inf", "End", "free", "st", "Bounds", "nan", "x" })
    m.AddVariable(name, -2, 2);
  m.AddPair(0, 1, 1.0);
  m.AddRow("r", { { 2, 1.0 }, { 3, 1.0 } }, polycube::qp::Sense::GreaterEqual, 1.0);
  const std::string once = polycube::qp::WriteLP(m);
  const polycube::qp::Model read = polycube::qp::ParseLP(once, "once.lp");
  ASSERT_EQ(read.variables.size(), m.variables.size());
  EXPECT_EQ(read.variables[0].name, "v_inf");
  EXPECT_EQ(read.variables[1].name, "v_End");
  EXPECT_EQ(read.variables[6].name, "x");
  EXPECT_EQ(polycube::qp::WriteLP(read), once);
}

TEST(LPFormat, SolutionFilesUseTheLPNamesAndReadBackForTheReadModel)
{
  polycube::qp::Model m;
  for (const char* name : { "inf", "End", "x" })
    m.AddVariable(name, -5, 5);
  m.AddRow("r", { { 0, 1.0 }, { 2, -1.0 } }, polycube::qp::Sense::GreaterEqual, 1.0);
  const std::string lp = (std::filesystem::temp_directory_path() / "polycube_solution_test.lp").string();
  const std::string file = (std::filesystem::temp_directory_path() / "polycube_solution_test.start").string();
  polycube::qp::WriteLPFile(m, lp);
  const std::vector<long long> x{ 3, -4, 2 };
  polycube::qp::WriteSolutionFile(m, x, file);
  const polycube::qp::Model read = polycube::qp::ReadLPFile(lp);
  const polycube::qp::SolutionValues back = polycube::qp::ReadSolutionFile(read, file);
  EXPECT_EQ(back.x, x);
  EXPECT_EQ(back.missing, 0);
  EXPECT_EQ(back.fractional, 0);
  const polycube::qp::Result r = polycube::qp::Solve(read, polycube::qp::Options(), &back.x);
  EXPECT_TRUE(r.startUsed);
  EXPECT_EQ(r.status, polycube::qp::Status::Optimal);
  // A file without one of the variables: counted as missing.
  { std::ofstream partial(file); partial << "v_inf = 1\nx 0.5\n"; }
  const polycube::qp::SolutionValues some = polycube::qp::ReadSolutionFile(read, file);
  EXPECT_EQ(some.missing, 1);
  EXPECT_EQ(some.fractional, 1);
  EXPECT_THROW(polycube::qp::WriteSolutionFile(m, { 1 }, file), polycube::InputError);
  std::filesystem::remove(lp);
  std::filesystem::remove(file);
}

TEST(IntegerQP, ValuesBeyondTheIntegerRangeAreRefused)
{
  // Found by the LP reader's fuzz harness: a variable fixed to 1e97 overflowed the conversion of the
  // solution to 64-bit integers (undefined behaviour). Bounds and targets past 2^52 are now input errors.
  Model fixed;
  fixed.AddVariable("c", 1e97, 1e97);
  EXPECT_THROW(Solve(fixed), InputError);
  Model target;
  target.AddVariable("x");
  target.AddTarget(0, 1.0, 1e20);
  EXPECT_THROW(Solve(target), InputError);
  Model fine;
  fine.AddVariable("x", -kMaxIntegerBound, kMaxIntegerBound);
  fine.AddTarget(0, 1.0, 12.4);
  const Result r = Solve(fine);
  ASSERT_TRUE(r.hasSolution);
  EXPECT_EQ(r.x[0], 12);
}

// The rows an infeasible model's result names hold no integer point by themselves, with the equalities
// (which merge variables) and the variables' own bounds: treeConflictRows (every leaf's certificate,
// presolve's bounds traced to their rows), and conflictRows when presolve found the contradiction (a cycle,
// two bounds). The root LP's conflictRows are its certificate's explicit rows only (BranchAndBound.cpp).
TEST(IntegerQP, TheRowsAnInfeasibleResultNamesContradictByThemselves)
{
  std::mt19937 rng(20261224);
  int named = 0, traced = 0;
  auto restricted = [](const Model& m, const std::vector<int>& rows) {
    Model only = m;
    only.rows.clear();
    for (size_t r = 0; r < m.rows.size(); ++r)
      if (m.rows[r].sense == Sense::Equal || std::binary_search(rows.begin(), rows.end(), static_cast<int>(r)))
        only.rows.push_back(m.rows[r]);
    return only;
  };
  for (int trial = 0; trial < 3000; ++trial)
  {
    const int box = 3;
    Model m = RandomModel(rng, 2 + trial % 3, box);
    const Model extra = RandomModel(rng, static_cast<int>(m.variables.size()), box); // more rows, same variables
    for (const Row& row : extra.rows)
      m.rows.push_back(row);
    for (size_t r = 0; r < m.rows.size(); ++r)
      m.rows[r].name = "r" + std::to_string(r);
    if (Enumerate(m, -box, box).feasible)
      continue;
    Options options;
    options.cutRounds = 0; // cuts would leave the tree untraced
    const Result r = Solve(m, options);
    ASSERT_EQ(r.status, Status::Infeasible) << "trial " << trial;
    EXPECT_TRUE(std::is_sorted(r.treeConflictRows.begin(), r.treeConflictRows.end()));
    const bool rootLP = r.message.find("LP relaxation infeasible") != std::string::npos;
    for (const std::vector<int>* rows : { &r.conflictRows, &r.treeConflictRows })
    {
      if (rows->empty() || (rows == &r.conflictRows && rootLP))
        continue;
      (rows == &r.conflictRows ? named : traced) += 1;
      EXPECT_FALSE(Enumerate(restricted(m, *rows), -box, box).feasible)
        << "trial " << trial << " " << r.message << "\n" << WriteLP(m);
    }
  }
  EXPECT_GT(named, 50);
  EXPECT_GT(traced, 50);
}
