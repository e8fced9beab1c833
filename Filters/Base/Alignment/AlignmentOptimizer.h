// The thesis's algorithm 5.1 on a polycube on the grid: repeated steps (Voronoi pairs and dummies of the
// current polycube -> model -> exact integer QP) until a step makes no new alignment or MaxIterations, then
// the final optimisation (alpha = 1, beta = 0, every alignment kept). Each result is validated; a step whose
// result fails is not accepted. Also the quantization-only reference (alpha = 1, beta = 0 from the start, same
// grid and constraints as step 1), because much of a reduction can come from rounding alone.
//
// Vertex collapse between corners that are not an attracting pair (the thesis's rows guard only those): when
// a solution makes two corners coincide, that pair gets the same half-space rows (from the step's input
// positions) and the step is solved again, until no corners coincide.
//
// Infeasible steps (the half-space rows of different pairs can contradict each other, more often on coarse
// grids): a minimal set of pairs whose rows cannot hold together with the rest (MinimalConflict.h) has its
// attempts dropped for that step, and the model is solved again. A model without the
// anti-collapse rows is never used.
#pragma once

#include "Alignment/AlignmentModel.h"
#include "Candidates/CandidatePairs.h"
#include "Common/ParameterRange.h"
#include "Mesh/HausdorffDistance.h"
#include "Candidates/DummyEdges.h"
#include "Solver/Search/IntegerQP.h"
#include "Polycube/Polycube.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace polycube
{

struct AlignmentOptions
{
  double alpha = 0.1;           // E_shape weight of the alignment steps (thesis default)
  double beta = 1.0;            // E_align weight
  int maxIterations = 10;       // steps at most (convergence usually comes first)
  int iterations = 0;           // > 0: stop after exactly this many steps (step-by-step use)
  bool finalStep = true;        // run the final optimisation (alpha = 1, beta = 0)
  bool quantizedReference = true; // also solve the quantization-only model
  bool keepFewerPatches = true; // output the quantized polycube when its layout has fewer patches (needs the reference)
  bool useTetGen = true;        // TetGen volume check of every result
  long nodeLimit = qp::kDefaultNodeLimit; // per solve
  double timeLimitSeconds = 0;  // per solve; 0: none
  std::string modelPrefix;      // when set: each model is written to <prefix>step1.lp, ..., final.lp, quantized.lp,
                                // and its solver start to <prefix>step1.start, ... (polycube-solve --start);
                                // a step solved again keeps its earlier models as step1.solve1.lp, ...
};

// The accepted ranges (OptimizeAlignment checks them).
namespace AlignmentRange
{
constexpr ParameterRange alpha{ 0.0, 1e6, false, true };
constexpr ParameterRange beta{ 0.0, 1e6 };
constexpr ParameterRange maxIterations{ 1, 1000 };
constexpr ParameterRange iterations{ 0, 1000 };
constexpr ParameterRange nodeLimit{ 1, 1e9 };
constexpr ParameterRange timeLimitSeconds{ 0.0, std::numeric_limits<double>::infinity() };
}

struct StepReport
{
  std::string step;          // "1", "2", ..., "f" (final), "q" (quantization only)
  double alpha = 0, beta = 0;
  int attempts = 0;          // attracting pairs tried
  int alignments = 0;        // attempts that became aligned
  int droppedAttempts = 0;   // attempts dropped to make the step feasible
  int guards = 0;            // corner pairs that collapsed and were guarded by half-space rows (re-solved)
  double objective = 0, bound = 0, gap = 0;
  std::string status;        // the solver's status
  bool proven = false;
  long nodes = 0;            // branch-and-bound nodes over all the step's solves
  double seconds = 0;        // solver time over all the step's solves (checks side by side both count)
  double wallSeconds = 0;    // the step's wall-clock time, from its first solve to its report (thesis)
  int solves = 0;            // solver runs: the step's model, re-solves after guarding, feasibility checks
  double distance = 0;       // sum over corners of |v - v_input|^2 after the step
  int64_t patches = -1;      // layout patches of the step's polycube (-1: none)
  double hausdorff = -1;     // its symmetric Hausdorff distance to the input (-1: not measured)
  bool accepted = false;     // passed validation
  std::string validation;    // the failed check when not accepted
};

struct AlignmentResult
{
  Polycube polycube;                 // the optimised polycube (integer grid coordinates)
  std::vector<StepReport> steps;     // 1, 2, ..., f; then q when quantizedReference
  std::vector<KeptAlignment> kept;   // every alignment kept at the end
  int totalAlignments = 0;
  double totalSeconds = 0;
  bool valid = false;                // the returned polycube passed validation
  bool hasQuantized = false;
  Polycube quantized;                // the quantization-only result
  int inputPatches = 0;              // layout patches of the input polycube (its corner planes)
  int optimizedPatches = 0;          // of the alignment steps' result
  int quantizedPatches = 0;          // of the quantized one (with the reference)
  int outputPatches = 0;             // of `polycube`
  bool outputIsQuantized = false;    // keepFewerPatches chose the quantized polycube as `polycube`
  HausdorffResult distance;          // of `polycube` from the input (symmetric Hausdorff, the input's units)
  std::vector<std::string> warnings;
};

// `input` has grid coordinates (floats allowed). `firstPairs`/`firstDummies`, when given, are used for step 1
// instead of being computed (the upstream filters' output). `progress(fraction, message)` is called per step.
// Throws InputError when no valid integer polycube exists on this grid (the message says why).
AlignmentResult OptimizeAlignment(const Polycube& input, const std::vector<CandidatePair>* firstPairs,
  const std::vector<DummyVertex>* firstDummies, const AlignmentOptions& options,
  const std::function<void(double, const std::string&)>& progress = nullptr);

// Throws InputError naming the first option outside its range (AlignmentRange).
void CheckAlignmentOptions(const AlignmentOptions& options);

// Sum over corners of |v - target|^2.
double ShapeDistance(const Polycube& pc, const std::vector<Vec3>& target);

} // namespace polycube
