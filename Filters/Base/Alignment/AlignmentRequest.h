// What AlignmentSolve asks of the core, in one place for every front end (the filter, and through it the
// Python pipeline, the ParaView macro and the command line): which method, its options, and the upstream
// chain's candidates and guards. Align resets the structure to the input polycube (the methods measure from
// it), converts the distance limit to grid units, checks every option whichever method uses it, and runs
// the method.
#pragma once

#include "Alignment/AlignmentOptimizer.h"
#include "Alignment/PlaneMerge.h"
#include "Candidates/CandidatePairs.h"
#include "Candidates/DummyEdges.h"
#include "Candidates/PlaneGuards.h"
#include "Polycube/Polycube.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

// The alignment methods: the thesis's algorithm 5.1 (integer QP steps on a grid), or plane merging (the
// coarsest layout within a distance, Alignment/PlaneMerge.h; the default).
enum class AlignmentMethod : int
{
  Thesis = 0,
  PlaneMerge = 1
};
constexpr AlignmentMethod kDefaultAlignmentMethod = AlignmentMethod::PlaneMerge;

// The candidates each method takes from VoronoiAdjacency: the thesis its own Voronoi pairs, plane merging
// every two neighbouring planes (PlaneOrder).
CandidateMode CandidateModeFor(AlignmentMethod method);

struct AlignmentRequest
{
  AlignmentMethod method = kDefaultAlignmentMethod;
  DistanceLimit maxDistance;      // PlaneMerge's limit
  AlignmentOptions options;       // the Thesis method's (PlaneMerge uses its time limit and TetGen switch)
  // The upstream chain's, when it computed them (empty: computed here as the default chain would).
  std::vector<CandidatePair> pairs;
  CandidateMode pairsMode = kDefaultCandidateMode; // what `pairs` are
  std::vector<DummyVertex> dummies;
  std::vector<PlaneGuard> guards;
};

struct AlignmentRun
{
  AlignmentResult result;
  double diagonal = 0.0;          // the input polycube's bounding-box diagonal, world units
  double maxDistance = -1.0;      // PlaneMerge's limit in world units (-1 for the Thesis method)
};

// `polycube` in grid coordinates; its corners are moved back to `inputPositions` (the input polycube's, one
// per corner) first. `gridSpacing`: world units per grid unit. Throws InputError on an option outside its
// range (naming it) or when the method cannot give a valid polycube.
AlignmentRun Align(Polycube polycube, const std::vector<Vec3>& inputPositions, double gridSpacing,
  const AlignmentRequest& request, const std::function<void(double, const std::string&)>& progress = nullptr);

} // namespace polycube
