#include "Volume/HexMeshOnModel.h"

#include "Common/Error.h"
#include "Volume/BoundaryRelax.h"
#include "Volume/HexPadding.h"
#include "Volume/HexUntangle.h"
#include "Volume/ModelSurface.h"
#include "Volume/WorstHexahedra.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace polycube
{

double EnclosedVolume(const std::vector<Vec3>& points, const std::vector<std::vector<int>>& polygons)
{
  double six = 0.0;
  for (const auto& poly : polygons)
    for (size_t k = 1; k + 1 < poly.size(); ++k)
      six += Dot(points[poly[0]], Cross(points[poly[k]], points[poly[k + 1]]));
  return six / 6.0;
}

namespace
{
constexpr double kFollowCosine = 0.7071; // a polycube edge and a model feature agree within 45 degrees
constexpr double kRelaxProgressShare = 0.2;    // of the progress, for evening out the boundary
constexpr double kReshapeProgressShare = 0.1;  // for reshaping around the worst hexahedra
constexpr double kImproveProgressShare = 0.1;  // for improving the worst hexahedra
constexpr double kSmoothProgressShare = 0.1;   // for raising the mean
constexpr double kShortestFeatureInSides = 2.0; // the shortest feature curve, in mean boundary quad sides

// Per point: whether it follows the model's sharp feature there, and whether it stays (follows it at a
// feature corner).
struct FeatureRoles
{
  std::vector<char> follows, stays;
};

// A boundary point follows the feature when it lies on an edge of the polycube (a quad side there runs along
// it: its two points share two face directions), a side of it along the edge runs along the feature on the
// model (within 45 degrees), and every such side ends on a feature (not where the feature stops short of the
// next point), and so do all the other points inside that polycube edge; at a feature corner, when it lies
// on a polycube edge.
FeatureRoles FeatureFollowers(const std::vector<BoundaryQuad>& quads, const std::vector<Vec3>& reference,
  const std::vector<Vec3>& at, const ModelSurface& surface)
{
  const auto faces = BoundaryFaceDirections(quads, reference);
  struct OnModel
  {
    ModelSurface::FeaturePlace place = ModelSurface::FeaturePlace::Smooth;
    Vec3 direction{ 0, 0, 0 }; // along the feature, on a curve
  };
  std::vector<OnModel> feature(reference.size());
  std::vector<char> aligned(reference.size(), 0), cut(reference.size(), 0), onEdge(reference.size(), 0);
  std::vector<std::vector<int>> alongEdge(reference.size()); // the points a side along a polycube edge joins
  for (const auto& q : quads)
    for (int p : q.points)
      feature[p].place = surface.Feature(at[p], &feature[p].direction);
  for (const auto& q : quads)
    for (int k = 0; k < 4; ++k)
    {
      const int a = q.points[k], b = q.points[(k + 1) % 4];
      int shared = 0;
      for (int d = 0; d < 6; ++d)
        shared += faces[a][d] && faces[b][d];
      if (shared < 2)
        continue;
      const Vec3 side = at[b] - at[a];
      for (const auto& [p, other] : { std::pair{ a, b }, std::pair{ b, a } })
      {
        onEdge[p] = 1;
        alongEdge[p].push_back(other);
        if (feature[other].place == ModelSurface::FeaturePlace::Smooth)
          cut[p] = 1;
        else if (feature[p].place == ModelSurface::FeaturePlace::Curve && Norm(side) > 0 &&
                 std::abs(Dot(side, feature[p].direction)) >= kFollowCosine * Norm(side))
          aligned[p] = 1;
      }
    }
  FeatureRoles roles{ std::vector<char>(reference.size(), 0), std::vector<char>(reference.size(), 0) };
  std::vector<char>& follows = roles.follows;
  for (size_t p = 0; p < reference.size(); ++p)
    follows[p] = feature[p].place == ModelSurface::FeaturePlace::Corner ? onEdge[p] : aligned[p] && !cut[p];
  // A polycube edge's points (those inside it, two face directions each, joined by its sides) follow the
  // feature all of them or none: a ridge along a part of the edge is no feature of the layout.
  std::vector<int> edgeOf(reference.size(), -1);
  std::vector<char> edgeFollows;
  auto inside = [&](int p) { return std::count(faces[p].begin(), faces[p].end(), 1) == 2; };
  for (size_t first = 0; first < reference.size(); ++first)
  {
    if (!onEdge[first] || !inside(static_cast<int>(first)) || edgeOf[first] >= 0)
      continue;
    const int id = static_cast<int>(edgeFollows.size());
    edgeFollows.push_back(1);
    std::vector<int> stack{ static_cast<int>(first) };
    edgeOf[first] = id;
    while (!stack.empty())
    {
      const int p = stack.back();
      stack.pop_back();
      edgeFollows[id] = edgeFollows[id] && follows[p];
      for (int q : alongEdge[p])
        if (inside(q) && faces[q] == faces[p] && edgeOf[q] < 0)
        {
          edgeOf[q] = id;
          stack.push_back(q);
        }
    }
  }
  for (size_t p = 0; p < reference.size(); ++p)
  {
    if (edgeOf[p] >= 0)
      follows[p] = edgeFollows[edgeOf[p]];
    roles.stays[p] = follows[p] && feature[p].place == ModelSurface::FeaturePlace::Corner;
  }
  return roles;
}
} // namespace

HexOnModel CarryHexMeshToModel(const HexahedralMesh& polycubeSpace, const std::vector<Vec3>& boundaryOnModel,
  const SurfaceMesh& model, const HexOnModelOptions& options,
  const std::function<void(double, const std::string&)>& progress)
{
  if (polycubeSpace.hexahedra.empty())
    throw InputError("the hex mesh has no hexahedra");
  if (boundaryOnModel.size() != polycubeSpace.points.size())
    throw InputError(Message("the hex mesh has ", polycubeSpace.points.size(), " points and ",
      boundaryOnModel.size(), " places on the model"));
  CheckParameter("UntangleRounds", options.untangleRounds, HexOnModelRange::untangleRounds);
  CheckParameter("RelaxRounds", options.relaxRounds, HexOnModelRange::relaxRounds);
  CheckParameter("ReshapePasses", options.reshapePasses, HexOnModelRange::reshapePasses);
  CheckParameter("ImproveSweeps", options.improveSweeps, HexOnModelRange::improveSweeps);
  CheckParameter("SmoothSweeps", options.smoothSweeps, HexOnModelRange::smoothSweeps);
  // The polycube's own hex mesh must be positive (the padding layer is built from it).
  const HexQuality given = MeasureHexQuality(polycubeSpace);
  if (given.inverted > 0)
    throw InputError(Message("hexahedron ", given.worstCell, " of the polycube's hex mesh is not positive (scaled "
      "Jacobian ", given.minimum, "): not a hex mesh of the polycube's volume"));
  const std::vector<char> boundary = BoundaryPoints(polycubeSpace);
  for (size_t p = 0; p < boundary.size(); ++p)
    if (boundary[p] && !(std::isfinite(boundaryOnModel[p][0]) && std::isfinite(boundaryOnModel[p][1]) &&
                         std::isfinite(boundaryOnModel[p][2])))
      throw InputError(Message("boundary point ", p, " of the hex mesh has no finite place on the model"));

  HexOnModel result;
  HexahedralMesh reference;
  std::vector<int> originalOf; // per point of `reference`: the boundary point of `polycubeSpace` it stands for
  if (options.padding)
  {
    PaddedHexMesh padded = PadBoundary(polycubeSpace);
    reference = std::move(padded.mesh);
    result.paddingHexahedra = static_cast<int>(reference.hexahedra.size() - polycubeSpace.hexahedra.size());
    originalOf.assign(reference.points.size(), -1);
    for (size_t i = 0; i < padded.copyOf.size(); ++i)
      originalOf[polycubeSpace.points.size() + i] = padded.copyOf[i];
  }
  else
  {
    reference = polycubeSpace;
    originalOf.assign(reference.points.size(), -1);
    for (size_t p = 0; p < boundary.size(); ++p)
      if (boundary[p])
        originalOf[p] = static_cast<int>(p);
  }
  // The boundary where the surface map puts it; the inside moves. Points no hexahedron uses (a dataset may
  // have them) stay as they are: nothing places them.
  result.mesh = reference;
  std::vector<char> movable(reference.points.size(), 0);
  for (const auto& hex : reference.hexahedra)
    for (int p : hex)
      movable[p] = 1;
  for (size_t p = 0; p < originalOf.size(); ++p)
    if (originalOf[p] >= 0)
    {
      movable[p] = 0;
      result.mesh.points[p] = boundaryOnModel[static_cast<size_t>(originalOf[p])];
    }
  // Every boundary point slides. One on an edge of the polycube, where the layout bends, follows a sharp
  // feature of the model it is on when the two run alike, and stays at a corner of them; any other slides
  // over the model's features as over its smooth parts (a crease the layout does not bend along, a scanned
  // model's ridge, holds no row of its points: two that followed one were drawn together and their edge
  // collapsed).
  const auto boundaryQuads = BoundaryQuads(reference);
  std::unique_ptr<ModelSurface> surface;
  std::vector<int> sliding;
  std::vector<char> followsFeature(reference.points.size(), 0);
  if (options.slideBoundary)
  {
    // A feature curve shorter than two sides of the boundary quads holds no row of their points (koala's
    // ridges: with none left out 4 hexahedra stay inverted; four sides drop a 4-cell box edge).
    double sides = 0.0;
    for (const auto& q : boundaryQuads)
      for (int k = 0; k < 4; ++k)
        sides += Norm(result.mesh.points[q.points[(k + 1) % 4]] - result.mesh.points[q.points[k]]);
    surface = std::make_unique<ModelSurface>(model, kShortestFeatureInSides * sides / (4.0 * boundaryQuads.size()));
    FeatureRoles roles = FeatureFollowers(boundaryQuads, reference.points, result.mesh.points, *surface);
    for (size_t p = 0; p < reference.points.size(); ++p)
      if (originalOf[p] >= 0 && !roles.stays[p])
        sliding.push_back(static_cast<int>(p));
    followsFeature = std::move(roles.follows);
  }
  // Progress: the boundary's rounds in the first part of [0, 1] (they cost a fraction of a volume round each),
  // the improvement's sweeps in the last, the untangling's in between.
  const bool relax = surface && options.relaxRounds > 0;
  const double relaxShare = relax ? kRelaxProgressShare : 0.0;
  const double improveShare = options.improveSweeps > 0 ? kImproveProgressShare : 0.0;
  const double smoothShare = options.smoothSweeps > 0 ? kSmoothProgressShare : 0.0;
  const double reshapeShare = options.reshapePasses > 0 ? kReshapeProgressShare : 0.0;
  const double untangleShare = 1.0 - relaxShare - reshapeShare - improveShare - smoothShare;
  if (relax)
  {
    const int rounds = options.relaxRounds;
    const BoundaryRelaxResult relaxed = RelaxBoundaryOnModel(boundaryQuads, reference.points, result.mesh.points,
      *surface, sliding, followsFeature, rounds, [&](int round, double least) {
        if (progress)
          progress(relaxShare * round / rounds, Message("evening out the boundary on the model: round ", round,
            " of at most ", rounds, ", smallest quad corner det J ", least));
      });
    result.relaxRounds = relaxed.rounds;
    result.relaxLeastBefore = relaxed.leastBefore;
    result.relaxLeastAfter = relaxed.leastAfter;
  }
  HarmonicHexExtension(reference, movable, result.mesh.points);
  result.harmonic = MeasureHexQuality(result.mesh);

  // The reference's unit in the model: the two volumes the (same) boundary quads enclose.
  std::vector<std::vector<int>> quads;
  for (const auto& q : boundaryQuads)
    quads.push_back({ q.points[0], q.points[1], q.points[2], q.points[3] });
  const double polycubeVolume = EnclosedVolume(reference.points, quads);
  const double mappedVolume = EnclosedVolume(result.mesh.points, quads);
  if (!(polycubeVolume > 0) || !(mappedVolume > 0))
    throw InputError(Message("the hex mesh's boundary encloses no positive volume (", polycubeVolume,
      " in the polycube, ", mappedVolume, " on the model): the surface map is turned over"));
  const double scale = std::cbrt(mappedVolume / polycubeVolume);
  result.slidingPoints = static_cast<int>(sliding.size());
  const int rounds = options.untangleRounds;
  const UntangleResult untangled = UntangleHexMesh(reference, movable, scale, result.mesh.points, rounds,
    surface.get(), sliding, followsFeature, [&](int round, double least) {
      if (progress)
        progress(relaxShare + untangleShare * std::min(1.0, static_cast<double>(round) / std::max(1, rounds)),
          Message("untangling: round ", round, round <= rounds ? Message(" of at most ", rounds) :
            Message(" (past ", rounds, ": still folded, the worst improving)"), ", smallest corner det J ", least,
            least > 0 ? " (nothing folded: shaping)" : " (folded)"));
    });
  result.untangleRounds = untangled.rounds;
  result.untangled = MeasureHexQuality(result.mesh);
  result.reshaped = result.untangled;
  if (options.reshapePasses > 0)
  {
    const int passes = options.reshapePasses;
    const double start = 1.0 - smoothShare - improveShare - reshapeShare;
    WorstReshapeResult reshaped = ReshapeAroundWorstHexahedra(reference, movable, scale, result.mesh.points, passes,
      surface.get(), sliding, followsFeature, [&](int pass, double worst) {
        if (progress)
          progress(start + reshapeShare * pass / passes, Message("reshaping around the worst hexahedra: pass ",
            pass + 1, " of at most ", passes, ", worst scaled Jacobian ", worst));
      });
    result.reshapePasses = reshaped.passes;
    result.reshaped = std::move(reshaped.quality);
  }
  if (options.improveSweeps > 0)
  {
    const int sweeps = options.improveSweeps;
    const WorstImproveResult improved = ImproveWorstHexahedra(reference, movable, result.mesh.points, sweeps,
      surface.get(), sliding, followsFeature, [&](int sweep, double worst) {
        if (progress)
          progress(1.0 - smoothShare - improveShare + improveShare * sweep / sweeps,
            Message("improving the worst hexahedra: sweep ", sweep, " of at most ", sweeps, ", worst scaled Jacobian ",
              worst));
      });
    result.improveSweeps = improved.sweeps;
    result.improveMoves = improved.moves;
    result.improved = MeasureHexQuality(result.mesh);
  }
  else
    result.improved = result.reshaped;
  if (options.smoothSweeps > 0 && result.improved.inverted == 0) // folded: the error below, said as it is
  {
    const int sweeps = options.smoothSweeps;
    const MeanRaiseResult smoothed = RaiseMeanScaledJacobian(reference, movable, result.mesh.points, sweeps,
      surface.get(), sliding, followsFeature, [&](int sweep, double mean) {
        if (progress)
          progress(1.0 - smoothShare + smoothShare * sweep / sweeps, Message("raising the mean: sweep ", sweep + 1,
            " of at most ", sweeps, ", mean scaled Jacobian ", mean));
      });
    result.smoothSweeps = smoothed.sweeps;
    result.smoothMoves = smoothed.moves;
    result.quality = MeasureHexQuality(result.mesh);
  }
  else
    result.quality = result.improved;
  if (result.quality.inverted > 0)
  {
    const int worst = result.quality.worstCell;
    const auto& hex = result.mesh.hexahedra[worst];
    const Vec3& at = result.mesh.points[hex[0]];
    // Those with a face on the surface: where the boundary's places, not the inside, leave no room (polycube-eval's
    // ghost, buste, blub: all of them; a detail of the model the polycube does not have, or a distorted map).
    std::vector<char> onSurface(result.mesh.hexahedra.size(), 0);
    for (const auto& q : boundaryQuads)
      onSurface[static_cast<size_t>(q.hexahedron)] = 1;
    int invertedOnSurface = 0;
    for (size_t h = 0; h < onSurface.size(); ++h)
      invertedOnSurface += onSurface[h] && !(result.quality.scaledJacobian[h] > 0);
    throw InputError(Message(result.quality.inverted, " of ", result.mesh.hexahedra.size(),
      " hexahedra stay inverted in the model after ", result.untangleRounds, " rounds of untangling and ",
      result.improveSweeps, " sweeps improving the worst (",
      invertedOnSurface, " of them with a face on the model's surface); the worst, "
      "hexahedron ", worst, result.mesh.references.empty() ? "" : Message(" (block ",
      result.mesh.references[worst] - 1, ")"), " near (", at[0], ", ", at[1], ", ", at[2], "), has scaled Jacobian ",
      result.quality.minimum, options.padding ? "" : " (padding is off: a hexahedron with two faces on a smooth "
      "part of the surface cannot be unfolded)"));
  }
  result.modelVolume = EnclosedVolume(model.points, model.polygons);
  result.hexVolume = EnclosedVolume(result.mesh.points, quads); // the same hexahedra: the same boundary quads
  return result;
}

} // namespace polycube
