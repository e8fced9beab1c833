// Branch-and-bound on the piecewise-linear relaxation of the presolved model (see IntegerQP.h): best-bound
// node order with a dive into the nearer child, reliability branching (pseudo-costs, learnt by strong
// branching while they are unknown), rounding for incumbents (the first one may be a given start), a
// neighbourhood search at the root and every few hundred nodes (the variables where the node's LP point
// and the incumbent differ, solved with the others fixed), and an artificial box for variables without
// finite bounds that is widened while the optimum touches it.
#include "Solver/Search/IntegerQP.h"

#include "Common/Error.h"
#include "Solver/Engine/LPEngine.h"
#include "Solver/Search/Presolve.h"
#include "Solver/Search/GomoryCuts.h"
#include "Solver/Search/ReducedSearch.h"
#include "Solver/Search/BlockDescent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <queue>
#include <stdexcept>

namespace polycube
{
namespace qp
{

namespace
{

// Reliability branching (BranchAndBound::LearnPseudoCosts): a variable's pseudo-cost is trusted after one
// observation per direction; at most 32 candidates per node, 30 dual simplex iterations per trial child
// (fewer candidates or more observations took more nodes and time on the large skylines, more candidates no
// fewer nodes: BENCHMARKS.md).
constexpr int kReliable = 1;
constexpr size_t kStrongCandidates = 32;
constexpr long kStrongIterations = 30;

// The neighbourhood search (BranchAndBound::SearchNeighbourhood, the "relaxation induced neighbourhood" of
// MIP solvers): the variables where a node's LP point and the incumbent differ are solved with the others
// fixed at the incumbent, in at most kNeighbourhoodNodes nodes, when they are at most half of the
// variables. At the root, then every Options::neighbourhoodInterval nodes while the searches have taken at
// most kNeighbourhoodTreeShare of the tree's nodes (what it finds: BENCHMARKS.md).
constexpr long kNeighbourhoodNodes = 2000;
constexpr double kNeighbourhoodShare = 0.5;
constexpr double kNeighbourhoodTreeShare = 0.2;

// Dual simplex iterations per LP solve at most: a safety net against cycling.
long LPIterationLimit(int columns)
{
  return 200000 + 200L * columns;
}

// A bound a branching set: the variable's bounds from then on.
struct BoundChange
{
  int variable;
  double lower, upper;
};

// Open nodes are many in large trees (thousands, each of a basis of LP-column size), so a node keeps only
// what its branchings changed and shares its parent's basis with its sibling.
struct Node
{
  std::vector<BoundChange> changes; // from the search's bounds, in branching order (a later one wins)
  // The parent's basis to start from; none: the engine's current one (a basis of the dual simplex is dual
  // feasible whatever the bounds, so any is a valid start, only farther).
  std::shared_ptr<const std::vector<RowRef>> basis;
  double bound;
  long id;
  int depth;
  int branchVariable = -1; // how this node was made from its parent (for the pseudo-costs)
  bool branchUp = false;
  double branchDistance = 0; // how far the parent's value moved to the new bound
};

// Pseudo-costs: per variable, the average LP bound increase per unit of rounding down and up, learnt from
// the children solved so far; the branching variable maximises the product of the two estimated gains.
struct PseudoCosts
{
  std::vector<double> sum[2];
  std::vector<int> count[2];
  explicit PseudoCosts(int n)
  {
    for (int d = 0; d < 2; ++d)
    {
      sum[d].assign(n, 0.0);
      count[d].assign(n, 0);
    }
  }
  void Update(int k, bool up, double distance, double gain)
  {
    if (distance <= 1e-9 || !std::isfinite(gain))
      return;
    sum[up][k] += std::max(0.0, gain) / distance;
    ++count[up][k];
  }
  double Estimate(int k, bool up) const
  {
    if (count[up][k] > 0)
      return sum[up][k] / count[up][k];
    double total = 0;
    int n = 0;
    for (size_t i = 0; i < sum[up].size(); ++i)
      if (count[up][i] > 0)
      {
        total += sum[up][i] / count[up][i];
        ++n;
      }
    return n > 0 ? total / n : 1.0;
  }
};

struct NodeOrder
{
  bool operator()(const Node& a, const Node& b) const
  {
    if (a.bound != b.bound)
      return a.bound > b.bound; // lowest bound first
    if (a.depth != b.depth)
      return a.depth < b.depth;
    return a.id > b.id;
  }
};

} // namespace


namespace
{

class BranchAndBound
{
public:
  BranchAndBound(const ReducedProblem& red, const RelaxedProblem& lp, const Options& options, Clock::time_point start,
    bool heuristics)
    : Red(red)
    , Limits(options)
    , Heuristics(heuristics)
    , Start(start)
    , Engine(MakeLPEngine(lp, options.basis))
    , Pseudo(red.n)
    , IterationLimit(LPIterationLimit(lp.numColumns))
  {
    for (auto& b : this->StrongBound)
      b.assign(red.n, { -1L, -kInfinity });
  }

  // Searches within the bounds (the artificial box included); `seed` (reduced, centred), when given and
  // feasible, is the first incumbent. The root starts from `rootBasis` (the root's cuts' last; empty: the
  // bound basis).
  SearchOutcome Search(const std::vector<double>& lower, const std::vector<double>& upper,
    const std::vector<bool>& artificialLower, const std::vector<bool>& artificialUpper,
    const std::vector<double>* seed, const std::vector<RowRef>& rootBasis)
  {
    Node root{ {}, nullptr, -kInfinity, 0, 0 };
    this->SearchLower = this->CurrentLower = lower;
    this->SearchUpper = this->CurrentUpper = upper;
    this->Engine->SetBounds(lower, upper);
    root.basis = std::make_shared<const std::vector<RowRef>>(
      rootBasis.empty() ? this->Engine->InitialBasis() : rootBasis);
    this->Current = root;
    this->HaveCurrent = true;
    this->Warm = false;
    if (seed && this->Feasible(*seed))
    {
      this->IncumbentValue = this->ReducedObjective(*seed);
      this->Out.incumbent = *seed;
      this->Out.haveIncumbent = true;
      this->Out.seeded = true;
    }
    while (this->HaveCurrent || !this->Open.empty())
    {
      if (!this->HaveCurrent && !this->PopOpenNode())
        continue;
      this->HaveCurrent = false;
      if (this->LimitReached())
        break;
      ++this->Nodes;
      this->SolveNode();
      if (this->Out.stop != Status::Optimal)
        break;
      this->ReportProgress();
    }
    if (this->Out.stop != Status::Optimal)
      for (; !this->Open.empty(); this->Open.pop())
        this->Out.openBound = std::min(this->Out.openBound, this->Open.top().bound);
    if (this->Out.haveIncumbent)
      for (int k = 0; k < this->Red.n; ++k)
        if ((artificialLower[k] && this->Out.incumbent[k] <= lower[k]) ||
          (artificialUpper[k] && this->Out.incumbent[k] >= upper[k]))
          this->Out.touchedBox = true;
    return this->Out;
  }

  long Nodes = 0;
  long StrongBranchings = 0;
  long LPIterations() const { return this->Engine->Iterations(); }
  // The tree's counts with its neighbourhood searches' (solves: those searches).
  SearchCounts Counts() const
  {
    SearchCounts counts{ 0, this->Nodes, this->LPIterations(), this->StrongBranchings };
    counts.Add(this->Heuristic);
    return counts;
  }
  SearchCounts Heuristic; // the neighbourhood searches' counts

private:
  double Elapsed() const { return std::chrono::duration<double>(Clock::now() - this->Start).count(); }
  bool TimeUp() const { return qp::TimeUp(this->Limits, this->Start); }
  double Tolerance() const
  {
    return this->Out.haveIncumbent ? this->Limits.relativeGap * std::max(1.0, std::abs(this->IncumbentValue)) : 0.0;
  }

  // The best open node becomes current; false when it is pruned by the incumbent.
  bool PopOpenNode()
  {
    this->Current = this->Open.top();
    this->Open.pop();
    if (this->Current.basis)
      --this->OpenWithBasis;
    this->Warm = false;
    if (this->Current.bound >= this->IncumbentValue - this->Tolerance())
    {
      this->Out.closedBound = std::min(this->Out.closedBound, this->Current.bound);
      return false;
    }
    this->CurrentLower = this->SearchLower;
    this->CurrentUpper = this->SearchUpper;
    for (const BoundChange& c : this->Current.changes)
    {
      this->CurrentLower[c.variable] = c.lower;
      this->CurrentUpper[c.variable] = c.upper;
    }
    return true;
  }

  // Options::progress, every progressSeconds (the first after that long).
  void ReportProgress()
  {
    if (!this->Limits.progress)
      return;
    const Clock::time_point now = Clock::now();
    if (now < this->NextReport)
      return;
    this->NextReport = now + std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(this->Limits.progressSeconds));
    this->Limits.progress({ this->Nodes, static_cast<long>(this->Open.size()),
      std::chrono::duration<double>(now - this->Start).count(), this->Out.haveIncumbent });
  }

  bool LimitReached()
  {
    if (this->Nodes >= this->Limits.maxNodes)
      this->Out.stop = Status::NodeLimit;
    else if (this->TimeUp())
      this->Out.stop = Status::TimeLimit;
    else
      return false;
    this->PushOpen(this->Current);
    return true;
  }

  void PushOpen(const Node& node)
  {
    this->OpenWithBasis += node.basis ? 1 : 0;
    this->Open.push(node);
  }

  void SolveNode()
  {
    this->Engine->SetBounds(this->CurrentLower, this->CurrentUpper);
    if (!this->Warm && this->Current.basis)
      this->Engine->SetBasis(*this->Current.basis);
    const LPStatus status = this->Engine->Solve(this->IterationLimit, [this] { return this->TimeUp(); });
    if (status == LPStatus::Stopped) // the time limit, inside a (large) LP: this node stays open
    {
      --this->Nodes;
      this->PushOpen(this->Current);
      this->Out.stop = Status::TimeLimit;
      return;
    }
    if (status == LPStatus::IterationLimit)
      throw std::runtime_error("the LP relaxation did not converge (iteration limit); please report this model");
    if (status == LPStatus::Infeasible)
    {
      if (this->Nodes == 1)
        this->ExplainRootInfeasibility();
      this->TraceLeafCertificate();
      return;
    }
    const double value = this->Engine->Objective() + this->Red.constant;
    if (this->Nodes == 1)
      this->Out.rootBound = value;
    if (this->Current.branchVariable >= 0)
      this->Pseudo.Update(this->Current.branchVariable, this->Current.branchUp, this->Current.branchDistance,
        value - this->Current.bound);
    const Eigen::VectorXd x = this->Engine->X(); // strong branching moves the engine; this is the node's point
    if (value < this->IncumbentValue - this->Tolerance() && this->NeighbourhoodDue())
      this->SearchNeighbourhood(x);
    if (value >= this->IncumbentValue - this->Tolerance())
    {
      this->Out.closedBound = std::min(this->Out.closedBound, value);
      return;
    }
    const int branch = this->ChooseBranchAndRound(x, value);
    if (branch < 0)
    {
      this->Out.closedBound = std::min(this->Out.closedBound, value);
      this->Out.treeRowsTraced = this->Out.treeRowsTraced && this->Out.haveIncumbent; // closed without a proof
      return;
    }
    this->Branch(branch, x[branch], value);
  }

  // Whether the current node runs the neighbourhood search (Options::neighbourhoodInterval).
  bool NeighbourhoodDue() const
  {
    if (!this->Heuristics || !this->Out.haveIncumbent)
      return false;
    const long interval = this->Limits.neighbourhoodInterval;
    return this->Nodes == 1 ||
      (interval > 0 && this->Nodes % interval == 0 && this->Heuristic.nodes <= kNeighbourhoodTreeShare * this->Nodes);
  }

  // The incumbent improved where it differs from the LP point x: those variables solved with the others
  // fixed at the incumbent (a heuristic: a better solution, never a bound), within the search's bounds.
  void SearchNeighbourhood(const Eigen::VectorXd& x)
  {
    std::vector<int> free(this->Red.n, -1);
    int n = 0;
    for (int k = 0; k < this->Red.n; ++k)
      if (std::abs(x[k] - this->Out.incumbent[k]) > 1e-6)
        free[k] = n++;
    if (n == 0 || n > kNeighbourhoodShare * this->Red.n)
      return;
    Options sub = this->Limits;
    sub.maxNodes = std::min(this->Limits.maxNodes, kNeighbourhoodNodes);
    sub.progress = nullptr; // the tree reports, not its searches
    ImproveOnFreeSet(this->Red, free, n, sub, this->Start, this->SearchLower, this->SearchUpper, this->Out.incumbent,
      this->IncumbentValue, this->Heuristic);
  }

  // Appends the model rows of the engine's Farkas certificate: its explicit rows' origins and, with
  // `bounds`, the rows behind its bounds that the branching did not tighten (presolve's bounds from
  // single-variable rows; the variables' own bounds and the artificial box have none; a branching bound
  // needs none, its sibling covers the rest). False when it holds a cut (implied by rows it does not name)
  // or, with `bounds`, the problem keeps no rows behind its bounds (the heuristics' sub-problems).
  bool CertificateOrigins(std::vector<int>& origins, bool bounds) const
  {
    if (bounds && this->Red.lowerRow.size() != static_cast<size_t>(this->Red.n))
      return false;
    for (int r : this->Engine->CertificateRows())
    {
      if (r >= static_cast<int>(this->Red.rows.size()))
        return false;
      origins.push_back(this->Red.rows[r].origin);
    }
    if (bounds)
      for (const RowRef& bound : this->Engine->CertificateBounds())
      {
        const int k = bound.index;
        const bool lower = bound.kind == RowRef::Lower;
        if (k >= this->Red.n ||
          (lower ? this->CurrentLower[k] != this->SearchLower[k] : this->CurrentUpper[k] != this->SearchUpper[k]))
          continue;
        const int row = lower ? this->Red.lowerRow[k] : this->Red.upperRow[k];
        if (row >= 0)
          origins.push_back(row);
      }
    std::sort(origins.begin(), origins.end());
    origins.erase(std::unique(origins.begin(), origins.end()), origins.end());
    return true;
  }

  // The model rows of the root LP's Farkas certificate. None when it holds a cut (GomoryCuts.h): a cut is
  // implied by rows the certificate does not name, so the rows it does name need not contradict each other.
  // Its explicit rows only: presolve's bounds are not traced here (the alignment drops the attempts named,
  // and naming those behind the bounds too dropped more of them and left the handle's quantized reference
  // no grid).
  void ExplainRootInfeasibility()
  {
    std::vector<int> origins;
    if (!this->CertificateOrigins(origins, false))
    {
      this->Out.infeasibleWhy =
        "no integer point satisfies the rows (the LP relaxation is feasible; with the root's cuts it is not)";
      return;
    }
    std::string rows;
    for (int r : this->Engine->CertificateRows())
      rows += (rows.empty() ? "" : ", ") + this->Red.rows[r].name;
    this->Out.conflictRows = std::move(origins);
    this->Out.infeasibleWhy = "the rows " + (rows.empty() ? std::string("and bounds") : rows) +
      " cannot hold together (LP relaxation infeasible)";
  }

  // An infeasible node's certificate rows join the tree's (SearchOutcome::treeConflictRows); a cut among
  // them leaves the tree's set untraced.
  void TraceLeafCertificate()
  {
    if (!this->Out.treeRowsTraced)
      return;
    if (!this->CertificateOrigins(this->Out.treeConflictRows, true))
    {
      this->Out.treeRowsTraced = false;
      this->Out.treeConflictRows.clear();
    }
  }

  double ReducedObjective(const std::vector<double>& x) const { return qp::ReducedObjective(this->Red, x); }

  bool Feasible(const std::vector<double>& x) const
  {
    return qp::ReducedFeasible(this->Red, x, this->CurrentLower, this->CurrentUpper);
  }

  // The bound of the child of the current node with x_k <= floor(v) (up: >= ceil(v)) after at most
  // kStrongIterations dual simplex iterations: the basis stays dual feasible, so it is a lower bound even
  // when the LP is not finished. Infinity when the child is infeasible. The engine is left on the child.
  double StrongChildBound(int k, bool up, double v)
  {
    std::vector<double> lower = this->CurrentLower, upper = this->CurrentUpper;
    (up ? lower[k] : upper[k]) = up ? std::ceil(v) : std::floor(v);
    this->Engine->SetBounds(lower, upper);
    const LPStatus status = this->Engine->Solve(kStrongIterations, {}, /*trial=*/true);
    return status == LPStatus::Infeasible ? kInfinity : this->Engine->Objective() + this->Red.constant;
  }

  // Reliability branching: candidates whose pseudo-costs are not yet learnt (fewer than kReliable
  // observations in a direction) are tried on both sides for a few iterations first (strong branching), the
  // most fractional kStrongCandidates of them; what they show becomes their pseudo-costs. Early in the tree
  // the pseudo-costs are guesses, and the first branchings decide the size of the tree.
  void LearnPseudoCosts(const std::vector<int>& fractional, const Eigen::VectorXd& x, double value)
  {
    std::vector<std::pair<double, int>> unreliable;
    for (int k : fractional)
      if (std::min(this->Pseudo.count[0][k], this->Pseudo.count[1][k]) < kReliable)
      {
        const double fraction = x[k] - std::floor(x[k]);
        unreliable.push_back({ -std::min(fraction, 1.0 - fraction), k });
      }
    if (unreliable.empty())
      return;
    std::sort(unreliable.begin(), unreliable.end());
    if (unreliable.size() > kStrongCandidates)
      unreliable.resize(kStrongCandidates);
    this->Engine->SaveState();
    for (const auto& [priority, k] : unreliable)
    {
      if (this->TimeUp())
        break;
      for (const bool up : { false, true })
      {
        const double bound = this->StrongChildBound(k, up, x[k]);
        // A trial's infeasibility is not confirmed (LPEngine::Solve): it steers the pseudo-costs, never
        // closes the child.
        this->StrongBound[up][k] = { this->Nodes, std::isfinite(bound) ? bound : -kInfinity };
        const double distance = up ? std::ceil(x[k]) - x[k] : x[k] - std::floor(x[k]);
        // An infeasible child counts as a large gain (its branch closes at once).
        this->Pseudo.Update(k, up, distance, std::isfinite(bound) ? bound - value : 1e6 * (1.0 + std::abs(value)));
        this->Engine->RestoreState();
      }
      ++this->StrongBranchings;
    }
  }

  // The branching variable by pseudo-cost score (-1 when the LP point is integral); the rounded LP point
  // becomes the incumbent when it is feasible and better (exact at integral LP points).
  int ChooseBranchAndRound(const Eigen::VectorXd& x, double value)
  {
    std::vector<double> rounded(this->Red.n);
    std::vector<int> fractional;
    for (int k = 0; k < this->Red.n; ++k)
    {
      rounded[k] = std::round(x[k]);
      if (std::abs(x[k] - rounded[k]) > 1e-7)
        fractional.push_back(k);
    }
    if (!fractional.empty() && this->Limits.branching == Branching::Reliability)
      this->LearnPseudoCosts(fractional, x, value);
    int branch = -1;
    double bestScore = -1.0;
    for (int k : fractional)
    {
      const double fraction = x[k] - std::floor(x[k]);
      const double down = std::max(1e-6, this->Pseudo.Estimate(k, false) * fraction);
      const double up = std::max(1e-6, this->Pseudo.Estimate(k, true) * (1.0 - fraction));
      const double score = down * up;
      if (score > bestScore * (1.0 + 1e-12))
      {
        bestScore = score;
        branch = k;
      }
    }
    if (this->Feasible(rounded))
    {
      const double candidate = this->ReducedObjective(rounded);
      if (candidate < this->IncumbentValue || !this->Out.haveIncumbent)
      {
        this->IncumbentValue = candidate;
        this->Out.incumbent = rounded;
        this->Out.haveIncumbent = true;
      }
    }
    return branch;
  }

  // Two children on `branch`; dive into the nearer side (warm: the engine's basis is the child's), keep the
  // other open.
  void Branch(int branch, double v, double value)
  {
    Node down = this->Current, up = this->Current;
    down.changes.push_back({ branch, this->CurrentLower[branch], std::floor(v) });
    up.changes.push_back({ branch, std::ceil(v), this->CurrentUpper[branch] });
    const double basisBytes = static_cast<double>(this->Engine->Basis().size() * sizeof(RowRef));
    if ((this->OpenWithBasis + 1) * basisBytes <= this->Limits.openBasisMegabytes * (1 << 20))
      down.basis = up.basis = std::make_shared<const std::vector<RowRef>>(this->Engine->Basis());
    else
      down.basis = up.basis = nullptr;
    down.bound = up.bound = value;
    // A child tried by strong branching at this node starts with the bound the trial proved.
    if (this->StrongBound[0][branch].first == this->Nodes)
      down.bound = std::max(value, this->StrongBound[0][branch].second);
    if (this->StrongBound[1][branch].first == this->Nodes)
      up.bound = std::max(value, this->StrongBound[1][branch].second);
    down.depth = up.depth = this->Current.depth + 1;
    down.id = this->NextId++;
    up.id = this->NextId++;
    down.branchVariable = up.branchVariable = branch;
    down.branchUp = false;
    up.branchUp = true;
    down.branchDistance = v - std::floor(v);
    up.branchDistance = std::ceil(v) - v;
    const bool diveUp = (v - std::floor(v)) >= 0.5;
    this->PushOpen(diveUp ? down : up);
    this->Current = diveUp ? up : down;
    (diveUp ? this->CurrentLower : this->CurrentUpper)[branch] = diveUp ? std::ceil(v) : std::floor(v);
    this->HaveCurrent = true;
    this->Warm = true;
  }

  const ReducedProblem& Red;
  const Options& Limits;
  Clock::time_point NextReport = Clock::now() + std::chrono::duration_cast<Clock::duration>(
    std::chrono::duration<double>(this->Limits.progressSeconds));
  bool Heuristics; // the neighbourhood search (off in the heuristics' own sub-searches)
  Clock::time_point Start;
  std::unique_ptr<LPEngine> Engine;
  PseudoCosts Pseudo;
  long IterationLimit;
  // Per direction and variable: the node where strong branching last tried it and the child's bound then.
  std::vector<std::pair<long, double>> StrongBound[2];
  std::priority_queue<Node, std::vector<Node>, NodeOrder> Open;
  Node Current;
  std::vector<double> SearchLower, SearchUpper;   // the search's bounds (the artificial box included)
  std::vector<double> CurrentLower, CurrentUpper; // the current node's: the search's with its changes
  long OpenWithBasis = 0; // open nodes that keep a basis
  bool HaveCurrent = false;
  bool Warm = false; // the engine's basis is already the current node's
  long NextId = 1;
  double IncumbentValue = kInfinity; // reduced objective (without the model constant's rounding)
  SearchOutcome Out;
};

// The range of the targets and finite bounds: the artificial box is built around it.
std::pair<double, double> TargetRange(const ReducedProblem& red)
{
  double low = 0.0, high = 0.0;
  for (int k = 0; k < red.n; ++k)
  {
    if (red.W[k] > 0)
    {
      const double t = -red.b[k] / (2.0 * red.W[k]);
      low = std::min(low, t);
      high = std::max(high, t);
    }
    for (double v : { red.lower[k], red.upper[k] })
      if (std::isfinite(v))
      {
        low = std::min(low, v);
        high = std::max(high, v);
      }
  }
  return { low, high };
}


} // namespace

SearchOutcome SolveReduced(const ReducedProblem& red, const Options& options, Clock::time_point start,
  const std::vector<double>* seed, bool heuristics)
{
  // Artificial box for unbounded variables. Unit-step chains through every variable reach at most ~n beyond
  // the targets; a solution that touches the box makes it 16 times wider and solves again. A tight box keeps
  // the LP's numbers small.
  const auto [targetLow, targetHigh] = TargetRange(red);
  double margin = 10.0 + 2.0 * red.n;
  const RelaxedProblem lp = BuildRelaxation(red);
  if (options.basis == BasisKind::Dense && lp.numColumns > kMaxDenseLPColumns)
    throw InputError(Message("the model is too large for a dense LP basis: its relaxation has ", lp.numColumns,
      " columns after presolve (at most ", kMaxDenseLPColumns, " dense; the inverse would take ",
      static_cast<long>(8.0 * lp.numColumns * lp.numColumns / (1 << 20)), " MB): use the automatic (sparse) basis"));
  SearchCounts counts;
  while (true)
  {
    std::vector<double> lower(red.n), upper(red.n);
    std::vector<bool> artificialLower(red.n), artificialUpper(red.n);
    for (int k = 0; k < red.n; ++k)
    {
      artificialLower[k] = !std::isfinite(red.lower[k]);
      artificialUpper[k] = !std::isfinite(red.upper[k]);
      lower[k] = artificialLower[k] ? std::floor(targetLow - margin) : red.lower[k];
      upper[k] = artificialUpper[k] ? std::ceil(targetHigh + margin) : red.upper[k];
    }
    // The root's cuts (GomoryCuts.h), valid within this box; not in the heuristics' small sub-problems.
    const bool withCuts = heuristics && options.cutRounds > 0;
    RelaxedProblem cut; // lp and the cuts (copied only when there are rounds to run)
    RootCuts rootCuts;
    if (withCuts)
    {
      cut = lp;
      const auto beginRound = [&](int round, int cuts) {
        options.progress({ 0, 0, std::chrono::duration<double>(Clock::now() - start).count(), seed != nullptr,
          "root cuts", round, cuts });
      };
      rootCuts = AddRootCuts(cut, lower, upper, options.cutRounds, options.basis, LPIterationLimit(cut.numColumns),
        [&] { return TimeUp(options, start); },
        seed, options.progress ? std::function<void(int, int)>(beginRound) : nullptr);
    }
    counts.lpIterations += rootCuts.lpIterations;
    BranchAndBound search(red, withCuts ? cut : lp, options, start, heuristics);
    SearchOutcome out = search.Search(lower, upper, artificialLower, artificialUpper, seed, rootCuts.basis);
    counts.Add(search.Counts());
    if (out.touchedBox && margin < 1e12)
    {
      margin *= 16.0;
      continue; // the artificial box limited the solution: widen it and solve again
    }
    out.counts = counts;
    out.cuts = rootCuts.cuts;
    out.uncutRootBound = rootCuts.rounds > 0 ? rootCuts.boundBefore + red.constant : out.rootBound;
    out.lpColumns = lp.numColumns;
    return out;
  }
}

} // namespace qp
} // namespace polycube
