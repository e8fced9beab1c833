#include "Alignment/AlignmentRequest.h"

#include "Common/Error.h"
#include "Polycube/PolycubeSurface.h"

namespace polycube
{

CandidateMode CandidateModeFor(AlignmentMethod method)
{
  return method == AlignmentMethod::Thesis ? CandidateMode::Voronoi : CandidateMode::PlaneOrder;
}

AlignmentRun Align(Polycube pc, const std::vector<Vec3>& inputPositions, double gridSpacing,
  const AlignmentRequest& request, const std::function<void(double, const std::string&)>& progress)
{
  if (inputPositions.size() != pc.corners.size())
    throw InputError(Message("the structure has ", pc.corners.size(), " corners and ", inputPositions.size(),
      " input positions"));
  if (!(gridSpacing > 0))
    throw InputError("the grid spacing is not positive");
  // Both methods measure from the input polycube: the structure's input positions.
  for (size_t i = 0; i < pc.corners.size(); ++i)
    pc.corners[i].position = inputPositions[i];
  for (auto& f : pc.faces)
    f.coordinate = pc.corners[f.loops[0][0]].position[LabelAxis(f.label)];
  // Every option is checked, whichever method uses it: an absurd value is an error, not ignored.
  CheckAlignmentOptions(request.options);
  CheckParameter("MaxDistance", request.maxDistance.value, DistanceRange::value);

  AlignmentRun run;
  run.diagonal = PolycubeDiagonal(pc) * gridSpacing;
  if (request.method == AlignmentMethod::PlaneMerge)
  {
    run.maxDistance = request.maxDistance.unit == DistanceUnit::PercentOfDiagonal
      ? request.maxDistance.value / 100.0 * run.diagonal
      : request.maxDistance.value;
    PlaneMergeOptions options;
    options.maxDistance = run.maxDistance / gridSpacing;
    options.timeLimitSeconds = request.options.timeLimitSeconds;
    options.useTetGen = request.options.useTetGen;
    run.result = MergePlanes(pc, request.pairs.empty() ? nullptr : &request.pairs,
      request.guards.empty() ? nullptr : &request.guards, options, progress);
  }
  else
  {
    // The thesis's step 1 takes the upstream pairs only when they are its own (Voronoi) candidates.
    const bool voronoi = request.pairsMode == CandidateMode::Voronoi;
    run.result = OptimizeAlignment(pc, voronoi && !request.pairs.empty() ? &request.pairs : nullptr,
      request.dummies.empty() ? nullptr : &request.dummies, request.options, progress);
    if (!voronoi && !request.pairs.empty()) // what the request asked that the method did otherwise comes first
      run.result.warnings.insert(run.result.warnings.begin(),
        "the input's candidates are not Voronoi pairs: the Thesis method computed its own");
  }
  return run;
}

} // namespace polycube
