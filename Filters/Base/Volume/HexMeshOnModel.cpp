#include "Volume/HexMeshOnModel.h"

#include "Common/Error.h"
#include "Volume/BoundaryRelax.h"
#include "Volume/HexPadding.h"
#include "Volume/HexUntangle.h"
#include "Volume/ModelSurface.h"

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
  // Every boundary point slides (along a sharp feature of the model when it is on one) but those at the
  // features' corners.
  std::unique_ptr<ModelSurface> surface;
  std::vector<int> sliding;
  if (options.slideBoundary)
  {
    surface = std::make_unique<ModelSurface>(model);
    for (size_t p = 0; p < reference.points.size(); ++p)
      if (originalOf[p] >= 0 && surface->Feature(result.mesh.points[p]) != ModelSurface::FeaturePlace::Corner)
        sliding.push_back(static_cast<int>(p));
  }
  const auto boundaryQuads = BoundaryQuads(reference);
  if (surface && options.relaxRounds > 0)
  {
    const int rounds = options.relaxRounds;
    const BoundaryRelaxResult relaxed = RelaxBoundaryOnModel(boundaryQuads, reference.points, result.mesh.points,
      *surface, sliding, rounds, [&](int round, double least) {
        if (progress)
          progress(0.0, Message("evening out the boundary on the model: round ", round, " of at most ", rounds,
            ", smallest quad corner det J ", least));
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
    surface.get(), sliding, [&](int round, double least) {
      if (progress)
        progress(static_cast<double>(round) / std::max(1, rounds), Message("untangling: round ", round, " of at most ",
          rounds, ", smallest corner det J ", least, least > 0 ? " (nothing folded: shaping)" : " (folded)"));
    });
  result.untangleRounds = untangled.rounds;
  result.quality = MeasureHexQuality(result.mesh);
  if (result.quality.inverted > 0)
  {
    const int worst = result.quality.worstCell;
    const auto& hex = result.mesh.hexahedra[worst];
    const Vec3& at = result.mesh.points[hex[0]];
    throw InputError(Message(result.quality.inverted, " of ", result.mesh.hexahedra.size(),
      " hexahedra stay inverted in the model after ", result.untangleRounds, " rounds of untangling; the worst, "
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
