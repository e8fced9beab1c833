#include "Map/PolycubeMap.h"

#include "Common/Error.h"
#include "Common/ParallelFor.h"
#include "Map/ChartLayout.h"
#include "Map/LabelFlow.h"
#include "Map/PolycubeDeformation.h"
#include "Mesh/CellSplitting.h"
#include "Polycube/PolycubeExtraction.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>

namespace polycube
{

namespace
{
// A triangle's two edge vectors in an orthonormal frame of its own plane.
std::array<double, 4> PlanarFrame(const SurfaceMesh& mesh, const std::vector<int>& tri)
{
  const Vec3 e1 = mesh.points[tri[1]] - mesh.points[tri[0]], e2 = mesh.points[tri[2]] - mesh.points[tri[0]];
  const double l1 = Norm(e1);
  if (!(l1 > 0))
    return { 0, 0, 0, 0 };
  const Vec3 x = (1.0 / l1) * e1;
  const Vec3 n = Cross(e1, e2);
  const double ln = Norm(n);
  if (!(ln > 0))
    return { l1, 0, Dot(e2, x), 0 };
  const Vec3 y = Cross((1.0 / ln) * n, x);
  return { l1, 0, Dot(e2, x), Dot(e2, y) }; // columns (e1, e2) as (x, y)
}

// The polycube of one valid labeling, into `result`; false with `error` when it has none. Three tries, the
// cheapest first, the first without a fold kept (else the one with the fewest): from the mesh itself with the
// vertex-by-vertex untangling alone (enough for most CAD shapes, and the least distorted); from the label
// flow's guide (the mesh turned towards its polycube) with the foldover-free untangling too; from the mesh
// with both. A try that cannot order the planes (PlacementError) is skipped, and so is a try without folds
// that fails the final check: the polycube must be one (closed, manifold, axis-aligned, no fold, no
// self-intersection) as PolycubeExtract sees it.
bool Deform(const SurfaceMesh& mesh, const std::vector<int>& labels,
  const std::function<void(double, const std::string&)>& report, PolycubeMapResult& result, std::string& error)
{
  std::optional<PolycubeDeformation> best;
  std::string unplaced;
  std::vector<Vec3> guide;
  int flowIterations = 0;
  bool guided = false;
  std::string invalid; // the final check's verdict on a try without folds
  bool passed = false;
  for (int attempt = 0; attempt < 3 && !passed; ++attempt)
  {
    if (attempt == 1)
    {
      report(0.6, "polycube map: deforming again from the label flow's guide");
      const LabelFlow flow = FlowTowardsLabels(mesh, labels, kLabelFlowIterations);
      flowIterations = flow.iterations;
      guide = flow.points;
    }
    try
    {
      PolycubeDeformation deformed = DeformToPolycube(mesh, labels, attempt == 1 ? &guide : nullptr, attempt > 0);
      if (deformed.flipped == 0)
      {
        try
        {
          ExtractPolycube(deformed.polycube, ExtractionOptions());
          passed = true;
        }
        catch (const InputError& e)
        {
          if (invalid.empty())
            invalid = Message("the map's polycube is not valid: ", e.what());
          continue; // a try without folds that is no polycube: the next try may be one
        }
      }
      if (passed || !best || deformed.flipped < best->flipped)
      {
        best = std::move(deformed);
        guided = attempt == 1;
      }
    }
    catch (const PlacementError& e)
    {
      if (unplaced.empty())
        unplaced = e.what();
    }
  }
  if (!passed)
  {
    if (!invalid.empty())
      error = invalid;
    else if (!best)
      error = unplaced;
    else
    {
      const std::vector<int> flipped = FlippedTriangles(best->polycube, best->label);
      error = Message("the deformation leaves ", flipped.size(), " of ", best->polycube.polygons.size(),
        " triangles flipped (the first: triangle ", flipped.front(), ", label ", LabelName(best->label[flipped.front()]),
        "): charts with holes or reflex corners are not untangled yet");
    }
    return false;
  }
  PolycubeDeformation& deformed = *best;
  result.model = std::move(deformed.model);
  result.polycube = std::move(deformed.polycube);
  result.label = std::move(deformed.label);
  result.splitEdges = deformed.splitTriangles;
  result.chart = std::move(deformed.charts.chartOf);
  result.charts = static_cast<int>(deformed.charts.label.size());
  result.corners = static_cast<int>(deformed.charts.corners.size());
  result.distortion = MeasureDistortion(result.model, result.polycube);
  result.guided = guided;
  result.flowIterations = flowIterations;
  return true;
}

// The map with the charts of one labeling's options (MapToPolycube's steps after the checks of the input):
// true with `result` filled (its repairs appended), else false with `error`. The labelings, one per repair
// rule of `strategies` (LabelingRepair.h) from `start` (the cut at these options), each deformed in turn
// until one gives a valid polycube: the first rule's first, so what it maps is mapped as it was; then the
// others' valid ones by their energy E, the least first. E is the cut's own measure at these options (how far
// the labels are from the normals, and the boundaries), so the least is the labeling the repairs bent least:
// polycube-eval's B30, whose side strips made it valid by labelling most of it against its normals (area
// distortion 88.9 mean), maps with the corner caps' labeling (1.39). No valid labeling: the first rule's
// defect is the error; no valid deformation: the first labeling's deformation error.
bool MapWithLabeling(const SurfaceMesh& mesh, const EdgeAdjacency& oriented, const LabelingOptions& labeling,
  const ChartLabeling& start, int repairRounds, const std::vector<RepairStrategy>& strategies,
  const std::function<void(double, const std::string&)>& report, PolycubeMapResult& result, std::string& error,
  int& turnCaps)
{
  // The first rule's labeling alone (it maps most meshes); the others' only when it does not, side by side
  // (each depends on `start` alone), then deformed in order, as one by one.
  std::vector<RepairedLabeling> repaired(strategies.size());
  repaired[0] = RepairLabeling(mesh, oriented, labeling, start, repairRounds, strategies[0]);
  turnCaps += repaired[0].turnCaps;
  std::string labelingError; // the first rule's, when its labeling stays invalid
  if (!repaired[0].remaining.empty())
    labelingError = Message("the charts cannot be made a polycube's after ", repaired[0].repairs.size(),
      " repairs: ", repaired[0].remaining.front().what);
  std::vector<std::vector<int>> tried;
  std::string deformationError;
  const auto mapWith = [&](const RepairedLabeling& r) {
    if (!r.remaining.empty() || std::find(tried.begin(), tried.end(), r.labeling.label) != tried.end())
      return false;
    tried.push_back(r.labeling.label);
    report(0.5, Message("polycube map: ", r.charts.label.size(), " charts, ", r.repairs.size(), " repairs; deforming"));
    std::string failure;
    if (!Deform(mesh, r.labeling.label, report, result, failure))
    {
      if (deformationError.empty())
        deformationError = failure;
      return false;
    }
    for (const LabelingRepair& repair : r.repairs)
      result.repairs.push_back(Message("round ", repair.round, ": chart ", repair.chart, " (",
        LabelName(repair.label), ", ", repair.triangles, " triangles) ",
        repair.cap ? "keeps its label: " : "may not keep its label: ", repair.why));
    return true;
  };
  if (mapWith(repaired[0]))
    return true;
  ParallelFor(strategies.size() - 1, [&](size_t j) {
    repaired[j + 1] = RepairLabeling(mesh, oriented, labeling, start, repairRounds, strategies[j + 1]);
  });
  // The valid ones by their energy, the least first (ties in the rules' order: the same on any number of
  // threads).
  std::vector<size_t> order;
  for (size_t k = 1; k < strategies.size(); ++k)
  {
    turnCaps += repaired[k].turnCaps;
    if (repaired[k].remaining.empty())
      order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(),
    [&](size_t a, size_t b) { return repaired[a].labeling.energy < repaired[b].labeling.energy; });
  for (size_t k : order)
    if (mapWith(repaired[k]))
      return true;
  error = tried.empty() ? labelingError : deformationError;
  return false;
}

// The map at the user's Compactness first; when it gives none and SearchCompactness is on, at the others of
// the ladder (kCompactnessLadder) in turn: how dear boundaries should be depends on the shape (a plane's worth
// of noise wants them dear, a thin limb cheap), and each rung is the whole map, repairs and checks included.
// The rungs run with the first four repair rules and turn caps, then, when none maps, with the same rules
// relabelling those charts whole (only at a Compactness where a turn cap was made: elsewhere the labelings
// are the same), then with the repairs near the defects only: the last resort, after every Compactness with
// the others (a mesh that maps with those does not pay for it). Caps first at every Compactness: a rib's caps
// may map only at another Compactness than the user's, where relabelling its side whole maps at the user's
// (B38: a box, area distortion 368 mean; capped, at Compactness 8, 1.6). The repair that says which mapped
// goes at `inputRepairs` (after the input's own).
bool MapWithCompactnessLadder(const SurfaceMesh& mesh, const EdgeAdjacency& oriented,
  const PolycubeMapOptions& options, const std::function<void(double, const std::string&)>& report,
  size_t inputRepairs, PolycubeMapResult& result, std::string& error)
{
  std::vector<double> ladder{ options.labeling.compactness };
  for (double factor : kCompactnessLadder)
  {
    const double c = options.labeling.compactness * factor;
    if (options.searchCompactness && c <= LabelingRange::compactness.max &&
      std::find(ladder.begin(), ladder.end(), c) == ladder.end())
      ladder.push_back(c);
  }
  // RepairStrategy{ sideStrips, cornerCaps, nearDefects, turnCaps }.
  const std::vector<RepairStrategy> rules[] = {
    { { false, false, false, true }, { true, false, false, true }, { false, true, false, true },
      { true, true, false, true } },
    { {}, { true, false }, { false, true }, { true, true } }, { { false, false, true } }
  };
  constexpr size_t kWithoutTurnCaps = 1; // the same rules, charts relabelled whole instead of capped
  std::string firstError;
  std::vector<std::optional<ChartLabeling>> starts(ladder.size()); // each Compactness's cut, made once
  std::vector<int> turnCaps(ladder.size(), 0);                    // made at each Compactness by rules[0]
  const size_t steps = std::size(rules) * ladder.size();
  for (size_t step = 0; step < steps; ++step)
  {
    // Each step's own stages (0..1) as a slice of [0.1, 0.9], so the progress only goes forwards.
    const auto stepReport = [&](double fraction, const std::string& text) {
      report(0.1 + 0.8 * (static_cast<double>(step) + fraction) / static_cast<double>(steps), text);
    };
    const size_t rung = step % ladder.size(), group = step / ladder.size();
    if (group == kWithoutTurnCaps && turnCaps[rung] == 0)
      continue; // no turn cap made: these rules' labelings are the ones already tried
    const std::vector<RepairStrategy>& strategies = rules[group];
    LabelingOptions labeling = options.labeling;
    labeling.compactness = ladder[rung];
    const char* rule[] = { "", ", charts relabelled whole, not capped", ", repairs near the defects only" };
    stepReport(0.0, step == 0 ? std::string("polycube map: labelling the charts")
                              : Message("polycube map: no map yet; labelling the charts at Compactness ", ladder[rung],
                                  rule[group]));
    if (!starts[rung])
      starts[rung] = LabelCharts(mesh, oriented, labeling);
    std::string error;
    int caps = 0;
    const bool mapped = MapWithLabeling(mesh, oriented, labeling, *starts[rung], options.repairRounds, strategies,
      stepReport, result, error, caps);
    if (group == 0)
      turnCaps[rung] = caps;
    if (mapped)
    {
      result.compactness = ladder[rung];
      if (rung > 0)
        result.repairs.insert(result.repairs.begin() + static_cast<std::ptrdiff_t>(inputRepairs),
          Message("labeling: no polycube map at Compactness ", ladder[0], " (", firstError, "); Compactness ",
            ladder[rung], " gives one"));
      return true;
    }
    if (firstError.empty())
      firstError = error;
  }
  error = firstError;
  if (ladder.size() == 1)
    return false;
  std::string others;
  for (size_t rung = 1; rung < ladder.size(); ++rung)
    others += Message(rung == 1 ? "" : rung + 1 == ladder.size() ? " and " : ", ", ladder[rung]);
  error = Message(firstError, " (at Compactness ", ladder[0], "; ", others, " gave no map either)");
  return false;
}
} // namespace

MapDistortion MeasureDistortion(const SurfaceMesh& model, const SurfaceMesh& polycube)
{
  double modelArea = 0.0, polycubeArea = 0.0;
  for (size_t t = 0; t < model.polygons.size(); ++t)
  {
    modelArea += 0.5 * Norm(PolygonAreaNormal(model, static_cast<int>(t)));
    polycubeArea += 0.5 * Norm(PolygonAreaNormal(polycube, static_cast<int>(t)));
  }
  MapDistortion d;
  if (!(modelArea > 0) || !(polycubeArea > 0))
    return d;
  const double g = polycubeArea / modelArea;
  double areaSum = 0.0, angleSum = 0.0, weight = 0.0;
  d.areaMax = d.angleMax = 1.0;
  for (size_t t = 0; t < model.polygons.size(); ++t)
  {
    const auto p = PlanarFrame(model, model.polygons[t]), q = PlanarFrame(polycube, polycube.polygons[t]);
    const double detP = p[0] * p[3] - p[2] * p[1];
    const double a = 0.5 * std::abs(detP);
    if (!(a > 0))
      continue;
    // J = Q P^-1 (2 x 2): its singular values from its Frobenius norm and determinant.
    const double inv[4] = { p[3] / detP, -p[1] / detP, -p[2] / detP, p[0] / detP };
    const double j00 = q[0] * inv[0] + q[2] * inv[1], j01 = q[0] * inv[2] + q[2] * inv[3];
    const double j10 = q[1] * inv[0] + q[3] * inv[1], j11 = q[1] * inv[2] + q[3] * inv[3];
    const double det = std::abs(j00 * j11 - j01 * j10), frob = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
    const double root = std::sqrt(std::max(0.0, frob * frob - 4.0 * det * det));
    const double s1 = std::sqrt(0.5 * (frob + root)), s2 = std::sqrt(std::max(0.0, 0.5 * (frob - root)));
    const double r = det / g;
    const double area = r > 0 ? std::max(r, 1.0 / r) : 1e300;
    const double angle = s2 > 0 ? s1 / s2 : 1e300;
    areaSum += a * area;
    angleSum += a * angle;
    weight += a;
    d.areaMax = std::max(d.areaMax, area);
    d.angleMax = std::max(d.angleMax, angle);
  }
  d.areaMean = weight > 0 ? areaSum / weight : 1.0;
  d.angleMean = weight > 0 ? angleSum / weight : 1.0;
  return d;
}

PolycubeMapResult MapToPolycube(const SurfaceMesh& input, const PolycubeMapOptions& options,
  const std::function<void(double, const std::string&)>& progress)
{
  CheckParameter("RepairRounds", options.repairRounds, PolycubeMapRange::repairRounds);
  auto report = [&](double fraction, const std::string& text) {
    if (progress)
      progress(fraction, text);
  };
  PolycubeMapResult result;
  if (input.polygons.empty())
    throw InputError("the mesh is empty: no triangles");
  CleanReport clean;
  SurfaceMesh mesh = CleanSurface(input, 0.0, &clean); // exact duplicates only: the surface is the user's
  if (clean.mergedPoints > 0 || clean.droppedDegenerateCells > 0 || clean.unusedPoints > 0)
    result.repairs.push_back(Message("input: ", clean.mergedPoints, " duplicate points merged, ",
      clean.droppedDegenerateCells, " degenerate triangles and ", clean.unusedPoints, " unused points dropped"));
  EdgeAdjacency oriented = CheckClosedManifold(mesh, &clean); // closed, manifold, one piece, consistent
  const TriangulationReport split = TriangulatePolygons(mesh, &clean.sourceCell);
  if (split.polygons > 0)
  {
    result.repairs.push_back(Message("input: ", split.polygons, " polygons of up to ", split.largest,
      " points split into ", split.triangles, " triangles"));
    oriented = CheckClosedManifold(mesh, &clean);
  }
  if (SignedVolume(mesh) < 0)
  {
    FlipOrientation(mesh);
    result.repairs.push_back("input: the surface faced inwards and was reoriented");
    oriented = CheckClosedManifold(mesh, &clean); // the cells' edges are numbered the other way now
  }
  // A coarse mesh that does not map is refined (each triangle in four, the surface unmoved) and mapped again,
  // while it has fewer than kRefineBelowTriangles: too few triangles leave the cut no place for the boundaries.
  std::string firstError;
  for (int refinements = 0;; ++refinements)
  {
    std::string error;
    if (MapWithCompactnessLadder(mesh, oriented, options, report, result.repairs.size(), result, error))
    {
      report(0.9, Message("polycube map: ", result.charts, " charts, ", result.corners, " corners, 0 flipped"));
      return result;
    }
    if (firstError.empty())
      firstError = error;
    if (static_cast<int>(mesh.polygons.size()) >= kRefineBelowTriangles)
      throw InputError(refinements == 0 ? firstError
                                        : Message(firstError, "; its triangles split in four ", refinements,
                                            refinements == 1 ? " time" : " times", ", ", mesh.polygons.size(),
                                            " triangles: no map either"));
    SplitTrianglesInFour(mesh);
    oriented = CheckClosedManifold(mesh); // as closed and manifold as before: only the adjacency is new
    result.repairs.push_back(Message("input: no map of its ", mesh.polygons.size() / 4,
      " triangles: each split in four (the surface unmoved), ", mesh.polygons.size(), " triangles"));
    report(0.1, Message("polycube map: no map of a coarse mesh; its triangles split in four, ",
      mesh.polygons.size(), " triangles"));
  }
}

} // namespace polycube
