#include "Alignment/AlignmentOptimizer.h"

#include "Common/Error.h"
#include "Common/SharedCount.h"
#include "Solver/Format/LPFormat.h"
#include "Alignment/CheaperChecks.h"
#include "Alignment/MinimalConflict.h"
#include "Alignment/StepModelFiles.h"
#include "Alignment/PolycubeValidation.h"
#include "Layout/BaseComplex.h"
#include "Polycube/PolycubeGeometry.h"
#include "Polycube/PolycubeSurface.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

namespace polycube
{

double ShapeDistance(const Polycube& pc, const std::vector<Vec3>& target)
{
  double d = 0;
  for (size_t i = 0; i < pc.corners.size(); ++i)
  {
    const Vec3 v = pc.corners[i].position - target[i];
    d += Dot(v, v);
  }
  return d;
}

namespace
{

// Checks of which attempts conflict two at a time when the machine has a second core (MinimalConflict.h).
const bool kChecksSideBySide = std::thread::hardware_concurrency() > 1;

// The polycube with the solution's coordinates (faces follow their first corner).
Polycube Apply(const Polycube& pc, const AlignmentModel& m, const qp::Result& r)
{
  Polycube out = pc;
  for (size_t i = 0; i < out.corners.size(); ++i)
    for (int k = 0; k < 3; ++k)
      out.corners[i].position[k] = static_cast<double>(r.x[m.cornerVariable[i][k]]);
  for (auto& f : out.faces)
    f.coordinate = out.corners[f.loops[0][0]].position[LabelAxis(f.label)];
  return out;
}

struct StepSolve
{
  AlignmentModel model;
  qp::Result result;
  int dropped = 0;
};

class Optimizer
{
public:
  Optimizer(const Polycube& input, const AlignmentOptions& options)
    : Input(input)
    , Options(options)
  {
    for (const auto& c : input.corners)
      this->Target.push_back(c.position);
    this->SolverOptions.maxNodes = options.nodeLimit;
    this->SolverOptions.timeLimitSeconds = options.timeLimitSeconds;
  }

  // Solves one step's model; when infeasible, drops conflicting attempts until it is not and solves again.
  // What an earlier solve of the step dropped stays dropped (its guards only add rows, so what conflicted
  // still does). Throws InputError when even without any attempt the model is infeasible.
  StepSolve Solve(const Polycube& current, double alpha, double beta, const std::vector<CandidatePair>& pairs,
    const std::vector<DummyVertex>& dummies, const std::string& name)
  {
    AlignmentModelInput in;
    in.current = &current;
    in.target = &this->Target;
    in.alpha = alpha;
    in.beta = beta;
    in.pairs = &pairs;
    in.dummies = &dummies;
    in.kept = &this->Kept;
    in.guards = &this->Guards;
    in.attemptEnabled.assign(pairs.size(), 1);
    StepSolve s;
    for (int p : this->DroppedThisStep)
    {
      in.attemptEnabled[p] = 0;
      ++s.dropped;
    }
    s.model = BuildAlignmentModel(in);
    this->Save(s.model, name);
    s.result = this->Run(s.model, this->SolverOptions);
    if (s.result.status != qp::Status::Infeasible)
      return s;
    // Which attempts? First: is the model feasible with none of them?
    std::vector<int> attempts;
    for (size_t p = 0; p < pairs.size(); ++p)
      if (pairs[p].state == PairState::Attract && in.attemptEnabled[p])
        attempts.push_back(static_cast<int>(p));
    qp::Options feasibility = this->SolverOptions;
    feasibility.relativeGap = qp::kInfinity; // any integer point answers a check: the tree stops at the first
    // Feasibility only: the shape term anchors every variable (a zero objective leaves the solver's
    // artificial bounds as the only anchor) and keeps the LP well conditioned; no attraction.
    auto feasibilityModel = [&](const std::vector<char>& enabled) {
      AlignmentModelInput test = in;
      test.attemptEnabled = enabled;
      test.alpha = 1.0;
      test.beta = 0.0;
      return BuildAlignmentModel(test);
    };
    // Checks may run two at a time (FindMinimalConflict side by side): the counts are shared, progress is
    // reported from the caller's thread only; earlier feasible checks' points answer some without a solve.
    CheckWitnesses witnesses;
    std::mutex countLock;
    const std::thread::id caller = std::this_thread::get_id();
    ConflictChecks checks;
    checks.sideBySide = kChecksSideBySide;
    checks.feasible = [&](const std::vector<char>& enabled) {
      qp::Options options = feasibility;
      if (std::this_thread::get_id() != caller)
        options.progress = nullptr;
      const qp::Result r = SolveOrReport(feasibilityModel(enabled), options);
      if (r.hasSolution)
        witnesses.Found(enabled, r.x);
      const std::lock_guard<std::mutex> guard(countLock);
      this->Count(r);
      ++this->StepChecks;
      return r.status != qp::Status::Infeasible;
    };
    checks.known = [&](const std::vector<char>& enabled) {
      return witnesses.Answer(feasibilityModel(enabled).model) ? std::optional<bool>(true) : std::nullopt;
    };
    checks.settled = [&]() { witnesses.Settle(); };
    std::vector<char> none(pairs.size(), 0);
    const bool noneFeasible = checks.feasible(none);
    checks.settled();
    if (!noneFeasible)
    {
      throw InputError(Message("step ", name, ": the polycube cannot be put on this grid even without alignments (",
        s.result.message, "); use a finer grid (GridResolution or GridSpacing; HoldPlanesApart, --hold-planes-apart, "
        "gives the grid at which every two planes are a cell apart)"));
    }
    std::vector<char> enabled = in.attemptEnabled;
    // The solver names the rows of the contradiction (a cycle, presolve's two bounds, or the LP's Farkas
    // certificate): drop the attempts among them. When it names none (the LP is feasible, no integer point
    // is), a minimal set of attempts that cannot hold together: where the tree's proof says (CheaperChecks.h),
    // else FindMinimalConflict over them all.
    AlignmentModel lastModel = s.model;
    qp::Result last = s.result;
    // Without cut rounds a tree's leaves name only rows of the model, so an infeasible one says where its
    // contradiction is (ConflictFromTree); the step's own solve had cuts.
    qp::Options traced = feasibility;
    traced.cutRounds = 0;
    TreeConflictSearch tree;
    tree.build = feasibilityModel;
    tree.solve = [&](const AlignmentModel& check) {
      ++this->StepChecks;
      return this->Run(check, feasibility);
    };
    if (last.conflictRows.empty()) // the same rows (the objective aside), solved to be traced
    {
      lastModel = feasibilityModel(enabled);
      if (qp::Result r = this->Run(lastModel, traced); r.status == qp::Status::Infeasible)
        last = std::move(r);
    }
    while (true)
    {
      int removed = 0;
      for (int row : last.conflictRows)
      {
        const int p = lastModel.pairOfRow[row];
        if (p >= 0 && enabled[p])
        {
          enabled[p] = 0;
          ++removed;
          ++s.dropped;
        }
      }
      if (removed == 0)
      {
        std::vector<int> candidates;
        for (int p : attempts)
          if (enabled[p])
            candidates.push_back(p);
        std::vector<int> conflict =
          ConflictFromTree(lastModel, last.treeConflictRows, enabled, candidates, checks, witnesses, tree);
        if (conflict.empty())
          conflict = FindMinimalConflict(enabled, candidates, checks);
        for (int p : conflict)
        {
          enabled[p] = 0;
          ++removed;
          ++s.dropped;
        }
        if (removed == 0)
          throw std::logic_error("no minimal set of conflicting attempts found");
      }
      lastModel = feasibilityModel(enabled);
      last = this->Run(lastModel, traced);
      if (last.status != qp::Status::Infeasible)
        break;
    }
    in.attemptEnabled = enabled;
    s.model = BuildAlignmentModel(in);
    this->Save(s.model, name);
    s.result = this->Run(s.model, this->SolverOptions);
    this->DroppedThisStep.clear();
    for (size_t p = 0; p < pairs.size(); ++p)
      if (!enabled[p] && pairs[p].state == PairState::Attract)
        this->DroppedThisStep.push_back(static_cast<int>(p));
    return s;
  }

  StepReport Report(const std::string& name, double alpha, double beta, const StepSolve& s)
  {
    StepReport r;
    r.step = name;
    r.alpha = alpha;
    r.beta = beta;
    r.droppedAttempts = s.dropped;
    r.status = qp::StatusName(s.result.status);
    r.proven = s.result.Proven();
    r.objective = s.result.objective;
    r.bound = s.result.bound;
    r.gap = s.result.gap;
    r.nodes = this->StepNodes;
    r.seconds = this->StepSeconds;
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - this->StepStart).count();
    r.solves = this->StepSolves;
    return r;
  }

  // With a model prefix: the step's model as <prefix><name>.lp and its start as .start, which
  // `polycube-solve MODEL.lp --start MODEL.start` solves again (README); a step solved again keeps its
  // earlier models as <name>.solve1.lp, ... (StepModelFiles.h); <name>.lp is always the last.
  void Save(const AlignmentModel& m, const std::string& name)
  {
    if (this->Options.modelPrefix.empty())
      return;
    const std::string file = this->Options.modelPrefix + name;
    int& saved = this->SavedSolves[name];
    if (saved == 0)
      RemoveEarlierSolves(file); // of an earlier run into the same folder
    else
      MoveModelFiles(file, EarlierSolve(file, saved));
    ++saved;
    qp::WriteLPFile(m.model, file + ".lp", "PolycubeLayout step " + name);
    std::error_code ignored;
    if (const std::vector<long long>* start = m.Start())
      qp::WriteSolutionFile(m.model, *start, file + ".start");
    else
      std::filesystem::remove(file + ".start", ignored); // not an earlier solve's
  }

  // One solve, counted in the step's totals (a step's report covers every solve it took).
  qp::Result Run(const AlignmentModel& m, const qp::Options& options)
  {
    qp::Result r = SolveOrReport(m, options);
    this->Count(r);
    return r;
  }
  void Count(const qp::Result& r)
  {
    this->StepNodes += r.nodes;
    this->StepSeconds += r.seconds;
    ++this->StepSolves;
  }
  void StartStep()
  {
    this->Guards.clear();
    this->DroppedThisStep.clear();
    this->StepNodes = 0;
    this->StepSeconds = 0;
    this->StepStart = std::chrono::steady_clock::now();
    this->StepSolves = 0;
    this->StepChecks = 0;
  }

  void KeepLevelPairs(const std::vector<CandidatePair>& pairs)
  {
    for (const auto& p : pairs)
    {
      if (p.state != PairState::Attract && p.state != PairState::Aligned && p.state != PairState::NotChosen)
        continue;
      for (int k = 0; k < 3; ++k)
        if ((p.alignedAxes >> k) & 1)
          this->Add({ std::min(p.a, p.b), std::max(p.a, p.b), k });
    }
  }
  void Add(const KeptAlignment& a)
  {
    if (this->KeptSet.insert(a).second)
      this->Kept.push_back(a);
  }

  const Polycube& Input;
  const AlignmentOptions& Options;
  std::vector<Vec3> Target;
  qp::Options SolverOptions;
  std::vector<KeptAlignment> Kept;
  std::set<KeptAlignment> KeptSet;
  std::vector<int> DroppedThisStep; // attempts the current step's solves dropped (cleared by StartStep)
  std::vector<std::pair<int, int>> Guards; // lazily added anti-collapse pairs of the current step
  std::map<std::string, int> SavedSolves;  // per model name: the models saved so far (Save)
  long StepNodes = 0;                       // the current step's solves so far
  double StepSeconds = 0;
  std::chrono::steady_clock::time_point StepStart = std::chrono::steady_clock::now();
  SharedCount StepSolves; // read by the progress line while checks run side by side
  SharedCount StepChecks; // of StepSolves: the feasibility checks of the infeasible step's attempts
};

// Solves a step; while its solution makes corners coincide or puts a corner on an edge it does not end (a
// collapse the thesis's rows do not prevent: the corners were not an attracting pair; the second leaves every
// corner apart but the surface open: jittered voxel planes a fraction of a cell apart, rounded together, make
// collinear edges overlap), guards those pairs with half-space rows and solves again. Returns the last solve.
// `droppedFirst`: attempts left out from the first solve on.
StepSolve SolveGuarded(Optimizer& opt, const Polycube& current, double alpha, double beta,
  const std::vector<CandidatePair>& pairs, const std::vector<DummyVertex>& dummies, const std::string& name, int& guards,
  const std::vector<int>& droppedFirst = {})
{
  opt.StartStep();
  opt.DroppedThisStep = droppedFirst;
  for (int round = 0;; ++round)
  {
    StepSolve s = opt.Solve(current, alpha, beta, pairs, dummies, name);
    if (!s.result.hasSolution || round >= 20)
      return s;
    const Polycube next = Apply(current, s.model, s.result);
    std::vector<std::pair<int, int>> collapsed = CoincidentCorners(next);
    if (collapsed.empty()) // then the subtler collapse (the rounds before it stay as they were)
      collapsed = CornersOnEdges(next);
    if (collapsed.empty())
      return s;
    opt.Guards.insert(opt.Guards.end(), collapsed.begin(), collapsed.end());
    guards += static_cast<int>(collapsed.size());
  }
}

int Patches(const Polycube& polycube)
{
  return static_cast<int>(LayoutPatches(polycube));
}

// A step's layout patches and its distance from the input (results table).
void MeasureStep(StepReport& report, const Polycube& input, const Polycube& result)
{
  report.patches = LayoutPatches(result);
  report.hausdorff = PolycubeHausdorffDistance(input, result).estimate;
}

// A shape-only step (alpha = 1, beta = 0: the final step, and the quantization-only reference): solves,
// validates against `input`, fills `report`; `out` gets the result when it is accepted.
StepReport ShapeOnlyStep(Optimizer& opt, const Polycube& from, const std::vector<CandidatePair>& pairs,
  const std::vector<DummyVertex>& dummies, const std::string& model, const std::string& step, const Polycube& input,
  bool useTetGen, Polycube& out, const std::vector<int>& droppedFirst = {})
{
  int guards = 0;
  const StepSolve s = SolveGuarded(opt, from, 1.0, 0.0, pairs, dummies, model, guards, droppedFirst);
  StepReport report = opt.Report(step, 1.0, 0.0, s);
  report.guards = guards;
  if (!s.result.hasSolution)
  {
    report.validation = "no solution: " + s.result.message;
    return report;
  }
  const Polycube next = Apply(from, s.model, s.result);
  const ValidationResult v = ValidatePolycube(next, input, useTetGen);
  report.distance = ShapeDistance(next, opt.Target);
  report.accepted = v.valid;
  report.validation = v.failedCheck;
  if (v.valid)
  {
    out = next;
    MeasureStep(report, input, next);
  }
  return report;
}

} // namespace

namespace
{

// The phases of algorithm 5.1 on one input: the steps, the final step (from two starts), the
// quantization-only reference and the choice of the output.
// How often a long step's solves say where they are (AlignmentRun::WatchSolves).
constexpr double kSolveReportSeconds = 5.0;

class AlignmentRun
{
public:
  AlignmentRun(const Polycube& input, const AlignmentOptions& options,
    const std::function<void(double, const std::string&)>& progress)
    : Input(input)
    , Options(options)
    , Progress(progress)
    , Opt(input, options)
    , Current(input)
    , Steps(options.iterations > 0 ? options.iterations : options.maxIterations)
  {
  }

  // Steps until one aligns nothing (or the given number); throws InputError when step 1 gives no valid
  // integer polycube.
  void RunSteps(const std::vector<CandidatePair>* firstPairs, const std::vector<DummyVertex>* firstDummies)
  {
    bool haveValid = false; // the input (float) is not a valid integer result
    for (int step = 1; step <= this->Steps; ++step)
    {
      const std::string name = "step" + std::to_string(step);
      std::vector<CandidatePair> pairs = (step == 1 && firstPairs && !firstPairs->empty())
        ? *firstPairs
        : ComputeVoronoiPairs(this->Current).pairs;
      std::vector<DummyVertex> dummies = (step == 1 && firstDummies && !firstDummies->empty())
        ? *firstDummies
        : ComputeDummies(this->Current);
      if (step == 1)
      {
        this->StepOnePairs = pairs;
        this->StepOneDummies = dummies;
      }
      this->Opt.KeepLevelPairs(pairs); // pairs level now stay level (the input's alignments are never lost)
      this->WatchSolves(this->Opt, static_cast<double>(step - 1) / (this->Steps + 2), Message("step ", step));
      int guards = 0;
      const StepSolve s =
        SolveGuarded(this->Opt, this->Current, this->Options.alpha, this->Options.beta, pairs, dummies, name, guards);
      StepReport report = this->Opt.Report(std::to_string(step), this->Options.alpha, this->Options.beta, s);
      report.guards = guards;
      if (step == 1)
        this->StepOneDropped = this->Opt.DroppedThisStep;
      for (const auto& p : pairs)
        report.attempts += p.state == PairState::Attract ? 1 : 0;
      report.attempts -= s.dropped;
      if (!s.result.hasSolution)
      {
        report.validation = "no solution: " + s.result.message;
        this->Result.steps.push_back(report);
        this->Result.warnings.push_back(Message("step ", step, " found no solution (", s.result.message, "); stopped"));
        break;
      }
      const Polycube next = Apply(this->Current, s.model, s.result);
      const ValidationResult v = ValidatePolycube(next, this->Input, this->Options.useTetGen);
      report.distance = ShapeDistance(next, this->Opt.Target);
      if (!v.valid)
      {
        report.validation = v.failedCheck;
        this->Result.steps.push_back(report);
        this->Result.warnings.push_back(Message("step ", step, " was not accepted: ", v.failedCheck));
        break;
      }
      report.accepted = true;
      MeasureStep(report, this->Input, next);
      report.alignments = this->RecordAlignments(pairs, next);
      this->Result.totalAlignments += report.alignments;
      this->Result.steps.push_back(report);
      if (report.alignments == 0 && this->Options.iterations == 0 && this->Options.finalStep)
        this->BeforeConverged.emplace_back(this->Current, this->Opt); // the second start of the final step
      this->Current = next;
      haveValid = true;
      this->Say(static_cast<double>(step) / (this->Steps + 2), Message("step ", step, ": ", report.alignments, " alignments"));
      if (report.alignments == 0 && this->Options.iterations == 0)
        break; // converged
    }
    if (!haveValid)
    {
      const std::string why =
        this->Result.steps.empty() ? std::string("no step ran") : this->Result.steps.back().validation;
      throw InputError("no valid integer polycube was found: step 1 " + why);
    }
    this->Kept = this->Opt.Kept;
  }

  // The final step (alpha = 1, beta = 0: no attraction; the pairs' half-space rows still guard against
  // collapse) keeps every pair that is level where it starts. Decision: the last step aligned nothing, so its
  // polycube only has pairs pulled part-way, some of them level by chance; keeping those helps on some
  // models and hurts on others (it can even end with more patches than quantization alone). So the final
  // step runs from both the last step's polycube and the one before it (the last that aligned something,
  // or the input), and the result with fewer layout patches is kept (ties: the one nearer the input).
  void RunFinalStep()
  {
    std::vector<FinalCandidate> candidates;
    const double fraction = static_cast<double>(this->Steps) / (this->Steps + 2);
    this->WatchSolves(this->Opt, fraction, "final step");
    candidates.push_back(this->FinalFrom(this->Opt, this->Current, 0));
    for (auto& [from, o] : this->BeforeConverged)
    {
      this->WatchSolves(o, fraction, "final step (second start)");
      candidates.push_back(this->FinalFrom(o, from, candidates.size()));
    }
    const FinalCandidate* best = &candidates.front();
    for (const FinalCandidate& c : candidates)
      if (c.report.accepted &&
        (!best->report.accepted || c.patches < best->patches ||
          (c.patches == best->patches && c.report.distance < best->report.distance)))
        best = &c;
    this->KeepFinalModel(candidates, best);
    if (best->report.accepted)
    {
      this->Current = best->polycube;
      this->Kept = best->kept;
      this->CurrentPatches = best->patches;
    }
    else
      this->Result.warnings.push_back("the final step was not accepted: " + best->report.validation);
    this->Result.steps.push_back(best->report);
  }

  // Same grid and constraints as step 1, alpha = 1 and beta = 0 from the start; when it has fewer layout
  // patches than the steps' result (and KeepFewerPatches), it becomes the output. It starts without the
  // attempts step 1 dropped: the same rows, so (but for each one's guards) the same conflicts.
  void RunQuantizationReference()
  {
    Optimizer q(this->Input, this->Options);
    q.KeepLevelPairs(this->StepOnePairs);
    try
    {
      const StepReport report = ShapeOnlyStep(q, this->Input, this->StepOnePairs, this->StepOneDummies, "quantized",
        "q", this->Input, this->Options.useTetGen, this->Result.quantized, this->StepOneDropped);
      this->Result.hasQuantized = report.accepted;
      this->Result.steps.push_back(report);
    }
    catch (const InputError& e)
    {
      this->Result.warnings.push_back(std::string("the quantization-only reference failed: ") + e.what());
    }
    if (!this->Result.hasQuantized)
      return;
    this->Result.quantizedPatches = Patches(this->Result.quantized);
    // Decision (README, "Decisions"): the product's aim is the coarsest valid layout, so when quantization
    // alone does better than the alignment steps (it happens on coarse grids and on inputs already on the
    // grid), that is the output; the steps' table still says what the steps did.
    if (this->Options.keepFewerPatches && this->Result.quantizedPatches < this->Result.optimizedPatches)
    {
      this->Result.polycube = this->Result.quantized;
      this->Result.kept = q.Kept;
      this->Result.outputIsQuantized = true;
      this->Result.outputPatches = this->Result.quantizedPatches;
      this->Result.warnings.push_back(Message("quantization alone gives fewer patches than the alignment steps (",
        this->Result.quantizedPatches, " against ", this->Result.optimizedPatches,
        "): the output is the quantized polycube (turn KeepFewerPatches off to keep the steps' result)"));
    }
  }

  // The steps' (and final step's) result becomes the output.
  void SetOutput()
  {
    this->Result.polycube = this->Current;
    this->Result.kept = this->Kept;
    this->Result.valid = true;
    this->Result.optimizedPatches = this->CurrentPatches >= 0 ? this->CurrentPatches : Patches(this->Current);
    this->Result.outputPatches = this->Result.optimizedPatches;
    this->Say(static_cast<double>(this->Steps + 1) / (this->Steps + 2), "final step done");
  }

  AlignmentResult Result;

private:
  struct FinalCandidate
  {
    StepReport report;
    Polycube polycube;
    std::vector<KeptAlignment> kept;
    int patches = 0;
  };

  // Each candidate's model is written as final_start<k>.lp (and .start); the kept one becomes final.lp.
  static std::string FinalModelName(size_t k) { return "final_start" + std::to_string(k); }

  FinalCandidate FinalFrom(Optimizer& o, const Polycube& from, size_t index)
  {
    const std::vector<CandidatePair> pairs = ComputeVoronoiPairs(from).pairs;
    const std::vector<DummyVertex> dummies = ComputeDummies(from);
    o.KeepLevelPairs(pairs);
    FinalCandidate c;
    c.polycube = from;
    c.report =
      ShapeOnlyStep(o, from, pairs, dummies, FinalModelName(index), "f", this->Input, this->Options.useTetGen, c.polycube);
    c.kept = o.Kept;
    if (c.report.accepted)
      c.patches = Patches(c.polycube);
    return c;
  }

  void KeepFinalModel(const std::vector<FinalCandidate>& candidates, const FinalCandidate* best) const
  {
    if (this->Options.modelPrefix.empty())
      return;
    RemoveEarlierSolves(this->Options.modelPrefix + "final");
    for (size_t k = 0; k < candidates.size(); ++k)
      MoveModelWithEarlierSolves(this->Options.modelPrefix + FinalModelName(k),
        &candidates[k] == best ? this->Options.modelPrefix + "final" : std::string());
  }

  // The attempts of this step that became aligned; they are kept from now on.
  int RecordAlignments(const std::vector<CandidatePair>& pairs, const Polycube& next)
  {
    std::vector<char> dropped(pairs.size(), 0);
    for (int p : this->Opt.DroppedThisStep)
      dropped[p] = 1;
    int alignments = 0;
    for (size_t p = 0; p < pairs.size(); ++p)
    {
      const CandidatePair& pair = pairs[p];
      if (pair.state == PairState::Attract && !dropped[p] &&
        next.corners[pair.a].position[pair.axis] == next.corners[pair.b].position[pair.axis])
      {
        ++alignments;
        this->Opt.Add({ std::min(pair.a, pair.b), std::max(pair.a, pair.b), pair.axis });
      }
    }
    return alignments;
  }

  // A line at most every kSolveReportSeconds while the solves of `what` by `opt` run (qp::Options::progress):
  // a step is often many solves (guards, the checks of which attempts conflict), each too short to report alone.
  void WatchSolves(Optimizer& opt, double fraction, const std::string& what) const
  {
    if (!this->Progress)
      return;
    auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
    const Optimizer* solver = &opt;
    opt.SolverOptions.progressSeconds = kSolveReportSeconds;
    opt.SolverOptions.progress = [this, fraction, what, last, solver](const qp::SearchProgress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - *last < std::chrono::duration<double>(kSolveReportSeconds))
        return;
      *last = now;
      const std::string solve = Message(what, ": solve ", solver->StepSolves + 1, " (", solver->StepChecks,
        " of them checks of which attempts conflict), ");
      if (std::string(p.stage) == "tree")
        this->Say(fraction, Message(solve, p.nodes, " nodes, ", p.open, " open, ",
          p.haveSolution ? "a solution found" : "no solution yet", " (", std::lround(p.seconds), " s)"));
      else
        this->Say(fraction, Message(solve, p.stage, " round ", p.cutRound + 1, " (", p.cuts, " cuts so far, ",
          std::lround(p.seconds), " s)"));
    };
  }

  void Say(double fraction, const std::string& message) const
  {
    if (this->Progress)
      this->Progress(fraction, message);
  }

  const Polycube& Input;
  const AlignmentOptions& Options;
  const std::function<void(double, const std::string&)>& Progress;
  Optimizer Opt;
  Polycube Current;
  int CurrentPatches = -1; // of Current, when known
  int Steps;
  std::vector<KeptAlignment> Kept;
  std::vector<std::pair<Polycube, Optimizer>> BeforeConverged; // at most one
  std::vector<CandidatePair> StepOnePairs;
  std::vector<DummyVertex> StepOneDummies;
  std::vector<int> StepOneDropped; // of StepOnePairs: the attempts step 1 dropped
};

} // namespace

void CheckAlignmentOptions(const AlignmentOptions& options)
{
  CheckParameter("Alpha", options.alpha, AlignmentRange::alpha,
    "the shape term is what keeps the polycube near its input");
  CheckParameter("Beta", options.beta, AlignmentRange::beta);
  CheckParameter("MaxIterations", options.maxIterations, AlignmentRange::maxIterations);
  CheckParameter("Iterations", options.iterations, AlignmentRange::iterations);
  CheckParameter("SolverNodeLimit", static_cast<double>(options.nodeLimit), AlignmentRange::nodeLimit);
  CheckParameter("SolverTimeLimit (seconds)", options.timeLimitSeconds, AlignmentRange::timeLimitSeconds);
}

AlignmentResult OptimizeAlignment(const Polycube& input, const std::vector<CandidatePair>* firstPairs,
  const std::vector<DummyVertex>* firstDummies, const AlignmentOptions& options,
  const std::function<void(double, const std::string&)>& progress)
{
  const auto start = std::chrono::steady_clock::now();
  CheckAlignmentOptions(options);
  AlignmentRun run(input, options, progress);
  run.Result.inputPatches = Patches(input);
  run.RunSteps(firstPairs, firstDummies);
  if (options.finalStep)
    run.RunFinalStep();
  run.SetOutput();
  if (options.quantizedReference)
    run.RunQuantizationReference();
  run.Result.distance = PolycubeHausdorffDistance(input, run.Result.polycube);
  run.Result.totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run.Result;
}

} // namespace polycube
