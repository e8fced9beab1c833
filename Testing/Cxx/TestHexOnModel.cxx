// The hex mesh carried into the model (issue 26): the scaled Jacobian by hand, a box mapped to itself (every
// hexahedron a box), a smoothly warped box (every element positive, blocks kept), a box carried onto a sphere
// (the case padding exists for: without it the corner hexahedra cannot unfold), volumes, errors.
#include "Common/Error.h"
#include "Common/FoldoverEnergy.h"
#include "Volume/BoundaryRelax.h"
#include "Volume/HexMeshOnModel.h"
#include "Volume/HexPadding.h"
#include "Volume/HexQuality.h"
#include "Volume/HexUntangle.h"
#include "Volume/ModelSurface.h"
#include "Volume/SurfaceSliding.h"
#include "Volume/WorstHexahedra.h"
#include "TestHexMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <set>

using namespace polycube;
using polycube::testing::BoundarySurface;
using polycube::testing::BoxHexMesh;


TEST(HexQuality, ScaledJacobianByHand)
{
  std::array<Vec3, 8> cube{ Vec3{ 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 },
    { 1, 1, 1 }, { 0, 1, 1 } };
  EXPECT_NEAR(HexScaledJacobian(cube), 1.0, 1e-15);
  std::array<Vec3, 8> box = cube;
  for (auto& p : box)
    p = { 3 * p[0], 0.5 * p[1], 2 * p[2] };
  EXPECT_NEAR(HexScaledJacobian(box), 1.0, 1e-15);
  std::array<Vec3, 8> sheared = cube; // the top moved by 1 along x: corner frames at 45 degrees
  for (int c = 4; c < 8; ++c)
    sheared[c][0] += 1.0;
  EXPECT_NEAR(HexScaledJacobian(sheared), std::sqrt(0.5), 1e-12);
  std::array<Vec3, 8> mirrored = cube; // reflected: every corner's frame turns over
  for (auto& p : mirrored)
    p[0] = -p[0];
  EXPECT_NEAR(HexScaledJacobian(mirrored), -1.0, 1e-15);
  std::array<Vec3, 8> flat = cube;
  for (int c = 4; c < 8; ++c)
    flat[c][2] = 0.0;
  EXPECT_LE(HexScaledJacobian(flat), 0.0);
}

TEST(HexPadding, OneLayerOneBoundaryFaceEach)
{
  const HexahedralMesh box = BoxHexMesh(3, 2, 2);
  const PaddedHexMesh padded = PadBoundary(box);
  const auto quads = BoundaryQuads(box);
  EXPECT_EQ(quads.size(), 2u * (3 * 2 + 3 * 2 + 2 * 2));
  EXPECT_EQ(padded.mesh.hexahedra.size(), box.hexahedra.size() + quads.size());
  EXPECT_EQ(padded.copyOf.size(), 4u * 3 * 3 - 2u * 1 * 1); // every point but the two inside
  // The new boundary is the copies, each hexahedron of the layer has one face on it, all positive.
  const auto outer = BoundaryQuads(padded.mesh);
  EXPECT_EQ(outer.size(), quads.size());
  for (const auto& q : outer)
  {
    EXPECT_GE(q.hexahedron, static_cast<int>(box.hexahedra.size()));
    for (int p : q.points)
      EXPECT_GE(p, static_cast<int>(box.points.size()));
  }
  const HexQuality quality = MeasureHexQuality(padded.mesh);
  EXPECT_EQ(quality.inverted, 0);
  EXPECT_EQ(padded.mesh.references.size(), padded.mesh.hexahedra.size());
}

// The graph Laplacian of a regular grid keeps affine functions: an affinely moved boundary puts every inner
// point where the same map does, to the solver's tolerance (conjugate gradients, not a factorization).
TEST(HexOnModel, HarmonicExtensionOfAnAffineBoundaryIsAffine)
{
  const HexahedralMesh box = BoxHexMesh(9, 7, 8);
  auto affine = [](const Vec3& p) {
    return Vec3{ 2.0 * p[0] + 0.5 * p[1] - 3.0, -0.25 * p[0] + 1.5 * p[1] + 0.75 * p[2], 0.5 * p[2] + 0.1 * p[0] + 7.0 };
  };
  std::vector<char> movable(box.points.size(), 0);
  std::vector<Vec3> model = box.points; // inner points start where the polycube has them
  for (size_t p = 0; p < box.points.size(); ++p)
  {
    const Vec3& q = box.points[p];
    movable[p] = q[0] > 0 && q[0] < 9 && q[1] > 0 && q[1] < 7 && q[2] > 0 && q[2] < 8;
    if (!movable[p])
      model[p] = affine(q);
  }
  HarmonicHexExtension(box, movable, model);
  for (size_t p = 0; p < box.points.size(); ++p)
    EXPECT_LT(Norm(model[p] - affine(box.points[p])), 1e-9) << "point " << p;
}

namespace
{
// A stand-in for an untangler: no energy to minimise (each round's L-BFGS stops at once), its smallest det J
// the next of a given sequence each time it is asked (once at the start, once a round).
struct ScriptedRounds
{
  std::function<double(int)> least;
  mutable int asked = 0;
  double eps = 1.0;
  double Energy(const std::vector<double>& x, std::vector<double>* g) const
  {
    if (g)
      g->assign(x.size(), 0.0);
    return 1.0;
  }
  double MinDet(const std::vector<double>&) const { return least(asked++); }
};

int RoundsRun(const std::function<double(int)>& least, int rounds, int foldedRounds)
{
  ScriptedRounds problem{ least };
  std::vector<double> x{ 0.0 };
  return RunFoldoverRounds(problem, x, rounds, 60, 50, [](int, double) {}, 1e-4, 20, foldedRounds).rounds;
}
} // namespace

TEST(FoldoverEnergy, RoundsGoOnPastTheirNumberWhileFoldedAndImproving)
{
  // Unfolds at the 150th round, improving all the way: 100 rounds alone stop folded; with 400 while folded,
  // the first unfolded round is the last.
  const auto unfoldsAt150 = [](int asked) { return -1.0 + asked / 150.0 + (asked >= 150 ? 0.01 : 0.0); };
  EXPECT_EQ(RoundsRun(unfoldsAt150, 100, 0), 100);
  EXPECT_EQ(RoundsRun(unfoldsAt150, 100, 400), 150);
  // Improving but never unfolding: up to the folded rounds' cap.
  EXPECT_EQ(RoundsRun([](int asked) { return -1.0 + asked * 1e-4; }, 100, 400), 400);
  // Stalled (no better than round 1 for 50 rounds): the stall rule stops it, cap or none.
  EXPECT_EQ(RoundsRun([](int) { return -0.5; }, 100, 400), 51);
  // Unfolded early: settled at once (nothing changes the energy), the folded rounds never used.
  EXPECT_EQ(RoundsRun([](int asked) { return asked == 0 ? -1.0 : 0.5; }, 100, 400), 1);
}

TEST(FoldoverEnergy, CubeRootWithinAFewUnitsOfTheLibrary)
{
  for (double x = 1e-99; x < 1e99; x *= 1.0371)
    EXPECT_NEAR(CubeRoot(x) / std::cbrt(x), 1.0, 4 * std::numeric_limits<double>::epsilon()) << x;
  for (double x : { 0.0, 1e-300, 1e300, -8.0 })
    EXPECT_EQ(CubeRoot(x), std::cbrt(x)) << x;
}

// Two inner points of a box pushed towards one another and a point of its top face slid towards a corner:
// the pattern search lifts every poor hexahedron above kImproveBelow, moves nothing fixed, keeps the face
// point on the face (walking on it), never lowers the worst, shortens no edge below half its length, and
// gives the same points twice.
TEST(HexOnModel, BoxMappedToItselfWithoutPaddingIsUnchanged)
{
  const HexahedralMesh box = BoxHexMesh(4, 3, 2);
  HexOnModelOptions options;
  options.padding = false;
  const HexOnModel result = CarryHexMeshToModel(box, box.points, BoundarySurface(box, box.points), options);
  EXPECT_EQ(result.quality.inverted, 0);
  EXPECT_NEAR(result.quality.minimum, 1.0, 1e-6);
  EXPECT_NEAR(result.quality.mean, 1.0, 1e-6);
  EXPECT_NEAR(result.hexVolume, 24.0, 1e-9);
  EXPECT_NEAR(result.modelVolume, 24.0, 1e-9);
  EXPECT_EQ(result.mesh.references, box.references);
  for (size_t p = 0; p < box.points.size(); ++p)
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(result.mesh.points[p][a], box.points[p][a], 1e-6);
}

TEST(HexOnModel, BoxMappedToItselfWithPaddingStaysGood)
{
  // Padding a solid with sharp edges costs angle there: the layer's hexahedra turn around each edge of the box
  // (at best 45 degrees at the edges, a cube corner's frame at its corners: 1/sqrt(3) = 0.577).
  const HexahedralMesh box = BoxHexMesh(4, 4, 4);
  const HexOnModel result = CarryHexMeshToModel(box, box.points, BoundarySurface(box, box.points));
  EXPECT_EQ(result.quality.inverted, 0);
  EXPECT_GT(result.quality.minimum, 0.5);
  EXPECT_GT(result.quality.mean, 0.8);
  EXPECT_EQ(result.paddingHexahedra, 6 * 16);
  EXPECT_NEAR(result.hexVolume, 64.0, 1e-9); // the boundary is the box's
  // Points on the box's edges slide along them, never off: as many on its features as the box has, its
  // eight corners where they were.
  const ModelSurface surface(BoundarySurface(box, box.points));
  const std::vector<char> boundary = BoundaryPoints(box);
  int onFeatures = 0, stillOnFeatures = 0, corners = 0;
  for (size_t p = 0; p < box.points.size(); ++p)
    onFeatures += boundary[p] && surface.OnFeature(box.points[p]);
  for (const Vec3& p : result.mesh.points)
    if (Norm(surface.Closest(p) - p) < 1e-9)
    {
      stillOnFeatures += surface.OnFeature(p);
      corners += surface.Feature(p) == ModelSurface::FeaturePlace::Corner;
    }
  EXPECT_EQ(stillOnFeatures, onFeatures);
  EXPECT_EQ(corners, 8);
}

TEST(HexOnModel, ACreaseInsideAPolycubeFaceIsWalkedOver)
{
  // A box whose top is a roof with its ridge along the hex points x = 2, inside the polycube's top face: a
  // gentle slope to the left, a steep one to the right (they meet at 48 degrees, a sharp feature). The ridge's
  // points are no edge of the layout, so they do not follow it: evening out the quads on the model moves them
  // off it (towards the steep side, whose quads are longer). The box's own edges keep their points.
  const HexahedralMesh box = BoxHexMesh(4, 4, 4);
  std::vector<Vec3> roof = box.points;
  for (Vec3& p : roof)
    if (p[2] == 4.0)
      p[2] += p[0] <= 2.0 ? 0.3 * p[0] : 0.6 - 0.6 * (p[0] - 2.0);
  const SurfaceMesh model = BoundarySurface(box, roof);
  const ModelSurface surface(model);
  ASSERT_EQ(surface.Feature({ 2.0, 2.0, 4.6 }), ModelSurface::FeaturePlace::Curve);
  const HexOnModel result = CarryHexMeshToModel(box, roof, model);
  EXPECT_EQ(result.quality.inverted, 0);
  const PaddedHexMesh padded = PadBoundary(box);
  int ridge = 0, offRidge = 0, boxEdges = 0, onBoxEdges = 0;
  for (size_t i = 0; i < padded.copyOf.size(); ++i)
  {
    const Vec3& from = roof[padded.copyOf[i]];
    const Vec3& at = result.mesh.points[box.points.size() + i];
    EXPECT_LT(Norm(surface.Closest(at) - at), 1e-9) << "point " << i;
    const bool top = from[2] > 3.5, inside = from[1] > 0.5 && from[1] < 3.5;
    if (top && from[0] == 2.0 && inside)
    {
      ++ridge;
      offRidge += at[0] > 2.0 + 1e-6 && surface.Feature(at) == ModelSurface::FeaturePlace::Smooth;
    }
    if (top && from[0] == 0.0 && inside) // the box's edge x = 0 of the top: a feature and a polycube edge
    {
      ++boxEdges;
      onBoxEdges += std::abs(at[0]) < 1e-9 && surface.OnFeature(at);
    }
  }
  EXPECT_EQ(ridge, 3);
  EXPECT_EQ(offRidge, 3);
  EXPECT_EQ(boxEdges, 3);
  EXPECT_EQ(onBoxEdges, 3);
  // Progress: the boundary's rounds first, in the first fifth, then the untangling's, then the reshaping's
  // passes around the worst, then the sweeps raising the mean, never going back.
  std::vector<std::pair<double, std::string>> steps;
  CarryHexMeshToModel(box, roof, model, {}, [&](double f, const std::string& text) { steps.push_back({ f, text }); });
  ASSERT_GT(steps.size(), 2u);
  EXPECT_NE(steps.front().second.find("evening out"), std::string::npos);
  EXPECT_LE(steps.front().first, 0.2);
  const auto isStage = [&](size_t k, const char* stage) { return steps[k].second.find(stage) != std::string::npos; };
  size_t lastUntangling = 0, firstReshaping = steps.size(), lastReshaping = 0, firstRaising = steps.size();
  for (size_t k = 0; k < steps.size(); ++k)
  {
    if (isStage(k, "untangling"))
      lastUntangling = k;
    if (isStage(k, "reshaping"))
    {
      firstReshaping = std::min(firstReshaping, k);
      lastReshaping = k;
    }
    if (isStage(k, "raising the mean"))
      firstRaising = std::min(firstRaising, k);
  }
  EXPECT_GT(lastUntangling, 0u);
  EXPECT_TRUE(isStage(steps.size() - 1, "untangling") || isStage(steps.size() - 1, "reshaping") ||
    isStage(steps.size() - 1, "raising the mean"))
    << steps.back().second;
  EXPECT_GT(firstReshaping, lastUntangling);
  EXPECT_LT(firstRaising, steps.size()); // this roof's mean rises over more than one sweep
  EXPECT_GT(firstRaising, std::max(lastUntangling, lastReshaping));
  for (size_t k = 0; k < steps.size(); ++k)
  {
    EXPECT_GE(steps[k].first, k > 0 ? steps[k - 1].first : 0.0) << steps[k].second;
    EXPECT_LE(steps[k].first, 1.0) << steps[k].second;
    if (steps[k].second.find("untangling") != std::string::npos)
      EXPECT_GE(steps[k].first, 0.2) << steps[k].second;
  }
}

TEST(HexOnModel, WarpedBoxEveryElementPositiveBlocksKept)
{
  const HexahedralMesh box = BoxHexMesh(6, 4, 4);
  std::vector<Vec3> warped = box.points;
  for (Vec3& p : warped)
    p = { p[0] + 0.4 * std::sin(0.5 * p[1]), p[1] + 0.3 * std::sin(0.6 * p[2] + 0.2 * p[0]),
      p[2] * (1.0 + 0.05 * p[0]) };
  const SurfaceMesh surface = BoundarySurface(box, warped);
  const ModelSurface onSurface(surface);
  for (bool padding : { false, true })
    for (bool slide : { false, true })
    {
      HexOnModelOptions options;
      options.padding = padding;
      options.slideBoundary = slide;
      const HexOnModel result = CarryHexMeshToModel(box, warped, surface, options);
      const std::string what = std::string(padding ? "padded" : "bare") + (slide ? ", sliding" : ", fixed");
      EXPECT_EQ(result.quality.inverted, 0) << what;
      EXPECT_GT(result.quality.minimum, padding ? 0.4 : 0.5) << what;
      EXPECT_GT(result.quality.mean, padding ? 0.8 : 0.9) << what;
      // Blocks: every hexahedron of the box keeps its reference; padding ones copy a neighbour's.
      for (size_t h = 0; h < box.hexahedra.size(); ++h)
        EXPECT_EQ(result.mesh.references[h], box.references[h]) << what;
      // The boundary lies where the surface map put it, or (sliding) on the model's surface.
      const auto boundary = BoundaryPoints(result.mesh);
      int slid = 0;
      for (size_t p = 0; p < boundary.size(); ++p)
        if (boundary[p])
        {
          const Vec3& at = result.mesh.points[p];
          const size_t source = padding ? PadBoundary(box).copyOf[p - box.points.size()] : p;
          EXPECT_LT(Norm(onSurface.Closest(at) - at), 1e-9) << what << " point " << p;
          slid += at != warped[source];
        }
      EXPECT_EQ(slid > 0, slide) << what;
      EXPECT_EQ(result.slidingPoints > 0, slide) << what;
      if (!slide) // the same boundary quads: the same enclosed volume
        EXPECT_NEAR(result.hexVolume, result.modelVolume, 1e-9 * result.modelVolume) << what;
      else // chords of the curved model moved along it
        EXPECT_NEAR(result.hexVolume, result.modelVolume, 0.01 * result.modelVolume) << what;
    }
}

TEST(HexOnModel, CubeOntoSphereNeedsPadding)
{
  // A cube's hex mesh with its boundary pushed radially onto the sphere: each cube corner's hexahedron has three
  // faces on a smooth surface, so (its boundary fixed) its frame at the corner is nearly flat (all three edges on
  // the sphere); the padding layer gives every boundary hexahedron one face on the surface, and room to turn.
  const int n = 8;
  const HexahedralMesh cube = BoxHexMesh(n, n, n);
  std::vector<Vec3> onSphere = cube.points;
  for (Vec3& p : onSphere)
  {
    const Vec3 d = p - Vec3{ n / 2.0, n / 2.0, n / 2.0 };
    p = (n / 2.0 / Norm(d)) * d;
  }
  const SurfaceMesh sphere = BoundarySurface(cube, onSphere);
  HexOnModelOptions noPadding; // and the boundary where the map puts it: the corner frames stay as they are
  noPadding.padding = false;
  noPadding.slideBoundary = false;
  const HexOnModel bare = CarryHexMeshToModel(cube, onSphere, sphere, noPadding);
  const HexOnModel padded = CarryHexMeshToModel(cube, onSphere, sphere);
  EXPECT_EQ(bare.quality.inverted, 0);
  EXPECT_LT(bare.quality.minimum, 0.1);
  EXPECT_EQ(padded.quality.inverted, 0);
  EXPECT_GT(padded.quality.minimum, 0.3);
  EXPECT_GT(padded.quality.mean, bare.quality.mean);
  EXPECT_EQ(padded.paddingHexahedra, 6 * n * n);
  // A ball of radius n/2 within the discretisation (the boundary quads are chords).
  const double ball = 4.0 / 3.0 * M_PI * std::pow(n / 2.0, 3);
  EXPECT_NEAR(padded.hexVolume, ball, 0.05 * ball);
  // Sliding moves the boundary along the faceted sphere: its quads cut the facets elsewhere (1.4% here).
  EXPECT_NEAR(padded.hexVolume, padded.modelVolume, 0.02 * padded.modelVolume);
}

TEST(HexOnModel, SquareRingOntoATorus)
{
  // The hex mesh of a square ring (a 12 x 12 x 4 box without its middle 4 x 4 x 4), its boundary carried onto
  // a round torus: each cross-section's square boundary pushed radially onto a circle, around the axis by its
  // angle. Genus 1 both sides; every hexahedron positive with the padding layer.
  const int n = 12;
  HexahedralMesh ring = BoxHexMesh(n, n, 4);
  std::vector<std::array<int, 8>> kept;
  std::vector<int> references;
  for (size_t h = 0; h < ring.hexahedra.size(); ++h)
  {
    const Vec3& p = ring.points[ring.hexahedra[h][0]];
    if (!(p[0] >= 4 && p[0] < 8 && p[1] >= 4 && p[1] < 8))
    {
      kept.push_back(ring.hexahedra[h]);
      references.push_back(ring.references[h]);
    }
  }
  ring.hexahedra = kept;
  ring.references = references;
  std::vector<Vec3> onTorus = ring.points;
  for (Vec3& p : onTorus)
  {
    const double x = p[0] - n / 2.0, y = p[1] - n / 2.0;
    const double rho = std::max(std::abs(x), std::abs(y)); // 2..6 across the ring, as a square
    const double angle = std::atan2(y, x);
    const double du = rho - 4.0, dz = p[2] - 2.0, length = std::hypot(du, dz);
    const double u = length > 0 ? 2.0 * du / length : 0.0, w = length > 0 ? 2.0 * dz / length : 0.0;
    p = { (4.0 + u) * std::cos(angle), (4.0 + u) * std::sin(angle), w }; // major radius 4, minor 2
  }
  const SurfaceMesh torus = BoundarySurface(ring, onTorus);
  // The boundary's Euler characteristic (quads): V - E + F = 0, a torus.
  std::set<std::pair<int, int>> edges;
  std::set<int> vertices;
  for (const auto& q : torus.polygons)
    for (int k = 0; k < 4; ++k)
    {
      vertices.insert(q[k]);
      edges.insert(std::minmax(q[k], q[(k + 1) % 4]));
    }
  EXPECT_EQ(static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) +
      static_cast<long>(torus.polygons.size()), 0);
  const HexOnModel result = CarryHexMeshToModel(ring, onTorus, torus);
  EXPECT_EQ(result.quality.inverted, 0);
  EXPECT_GT(result.quality.minimum, 0.05); // 0.09: a cross-section of 4 x 4 cells made round
  EXPECT_GT(result.quality.mean, 0.8);     // 0.87
  // The model is itself coarse (the quads it was made of): the sliding boundary's quads cut across its facets
  // (2.6% less here).
  EXPECT_NEAR(result.hexVolume, result.modelVolume, 0.05 * result.modelVolume);
}

TEST(BoundaryRelax, TwistedQuadsOnASphereUnfold)
{
  // A cube's boundary quads on a sphere (pushed radially), then twisted about the z axis by an angle growing
  // with height: the quads of the sides shear until some fold (a distorted surface map). Evened out on a fine
  // sphere, every corner is positive again, every point still on the sphere, the fixed one where it was.
  const int n = 6, fine = 24;
  const double kTwist = 3.0; // radians per unit of height
  const HexahedralMesh cube = BoxHexMesh(n, n, n);
  const HexahedralMesh fineCube = BoxHexMesh(fine, fine, fine);
  auto radial = [](Vec3 p, double half) {
    const Vec3 d = p - Vec3{ half, half, half };
    return (1.0 / Norm(d)) * d;
  };
  std::vector<Vec3> fineOnSphere = fineCube.points; // the boundary's; the inner points are no part of it
  const std::vector<char> fineBoundary = BoundaryPoints(fineCube);
  for (size_t p = 0; p < fineOnSphere.size(); ++p)
    if (fineBoundary[p])
      fineOnSphere[p] = radial(fineOnSphere[p], fine / 2.0);
  const ModelSurface sphere(BoundarySurface(fineCube, fineOnSphere));
  const std::vector<BoundaryQuad> quads = BoundaryQuads(cube);
  const std::vector<char> boundary = BoundaryPoints(cube);
  std::vector<Vec3> at = cube.points;
  for (size_t p = 0; p < at.size(); ++p)
    if (boundary[p])
    {
      const Vec3 d = radial(at[p], n / 2.0);
      const double angle = kTwist * d[2];
      at[p] = { std::cos(angle) * d[0] - std::sin(angle) * d[1], std::sin(angle) * d[0] + std::cos(angle) * d[1], d[2] };
    }
  std::vector<int> sliding;
  int fixedPoint = -1;
  for (size_t p = 0; p < boundary.size(); ++p)
    if (boundary[p])
    {
      at[p] = sphere.Closest(at[p]); // on the faceted sphere
      if (fixedPoint < 0)
        fixedPoint = static_cast<int>(p);
      else
        sliding.push_back(static_cast<int>(p));
    }
  const Vec3 fixedAt = at[fixedPoint];
  const BoundaryRelaxResult result = RelaxBoundaryOnModel(quads, cube.points, at, sphere, sliding, {}, 200);
  EXPECT_LT(result.leastBefore, 0.0); // folded
  EXPECT_GT(result.leastAfter, 0.1); // 0.17: three quads share each cube corner, at 120 degrees on the sphere
  EXPECT_GT(result.rounds, 1);
  EXPECT_EQ(at[fixedPoint], fixedAt);
  for (int p : sliding)
    EXPECT_LT(Norm(at[p] - sphere.Closest(at[p])), 1e-9) << "point " << p;
  // No rounds: nothing moves, and the measure is the same.
  std::vector<Vec3> again = at;
  const BoundaryRelaxResult none = RelaxBoundaryOnModel(quads, cube.points, again, sphere, sliding, {}, 0);
  EXPECT_EQ(none.rounds, 0);
  EXPECT_EQ(again, at);
  EXPECT_GT(none.leastBefore, 0.0); // (its targets are scaled to the area the quads have now)
}

TEST(ModelSurface, ClosestPointsAndSharpFeatures)
{
  // A box's surface (quads, fanned): its edges turn by 90 degrees, sharp; a face's inside is not.
  const HexahedralMesh box = BoxHexMesh(2, 2, 2);
  const ModelSurface surface(BoundarySurface(box, box.points));
  int triangle = -1;
  const Vec3 above = surface.Closest({ 1.2, 0.7, 3.5 }, &triangle);
  EXPECT_NEAR(above[0], 1.2, 1e-12);
  EXPECT_NEAR(above[1], 0.7, 1e-12);
  EXPECT_NEAR(above[2], 2.0, 1e-12);
  EXPECT_NEAR(surface.Normal(triangle)[2], 1.0, 1e-12); // outward
  EXPECT_FALSE(surface.OnFeature({ 1.2, 0.7, 2.0 }));
  EXPECT_FALSE(surface.OnFeature({ 1.0, 1.0, 2.0 })); // a point of the quads, not of a feature
  EXPECT_TRUE(surface.OnFeature({ 2.0, 0.7, 2.0 }));  // on an edge of the box
  EXPECT_TRUE(surface.OnFeature({ 0.0, 0.0, 0.0 }));  // a corner
  // Where a point may slide: along an edge of the box (inside a feature edge, or where two meet in line), not
  // at a corner of it.
  using Place = ModelSurface::FeaturePlace;
  Vec3 direction{ 0, 0, 0 };
  int edge = -1;
  EXPECT_EQ(surface.Feature({ 1.2, 0.7, 2.0 }), Place::Smooth);
  EXPECT_EQ(surface.Feature({ 2.0, 0.7, 2.0 }, &direction, &edge), Place::Curve);
  EXPECT_NEAR(std::abs(direction[1]), 1.0, 1e-12); // along y
  ASSERT_GE(edge, 0);
  EXPECT_EQ(surface.Feature({ 2.0, 1.0, 2.0 }, &direction), Place::Curve); // two edges of the box's in line
  EXPECT_NEAR(std::abs(direction[1]), 1.0, 1e-12);
  EXPECT_EQ(surface.Feature({ 0.0, 0.0, 0.0 }), Place::Corner);
  EXPECT_EQ(surface.Feature({ 2.0, 2.0, 2.0 }), Place::Corner);
  // The closest point of the feature edges, from a place on them: on the edge x = z = 2.
  int on = -1;
  const Vec3 along = surface.ClosestOnFeature({ 2.3, 1.4, 2.2 }, { 2.0, 0.7, 2.0 }, edge, &on);
  EXPECT_NEAR(along[0], 2.0, 1e-12);
  EXPECT_NEAR(along[1], 1.4, 1e-12);
  EXPECT_NEAR(along[2], 2.0, 1e-12);
  EXPECT_NEAR(std::abs(surface.FeatureDirection(on)[1]), 1.0, 1e-12);
}

TEST(ModelSurface, WalksOnTheSurfaceAndAlongFeatures)
{
  const HexahedralMesh box = BoxHexMesh(2, 2, 2);
  const ModelSurface surface(BoundarySurface(box, box.points));
  // On the top face (z = 2) towards +x: 0.8 to the box's edge x = 2, then the rest down the side, turned
  // about the edge (a closest point would have stopped on the edge: every place beyond it is closest there).
  int triangle = -1, ended = -1;
  const Vec3 start = surface.Closest({ 1.2, 0.7, 2.0 }, &triangle);
  const Vec3 over = surface.WalkOnSurface(start, triangle, { 1.5, 0.0, 0.0 }, &ended);
  EXPECT_NEAR(over[0], 2.0, 1e-12);
  EXPECT_NEAR(over[1], 0.7, 1e-12);
  EXPECT_NEAR(over[2], 1.3, 1e-12);
  EXPECT_NEAR(surface.Normal(ended)[0], 1.0, 1e-12); // on the side x = 2
  // Within the face, across the triangles its quads were fanned into: a straight line.
  const Vec3 inside = surface.WalkOnSurface(start, triangle, { 0.5, 0.9, 0.0 }, &ended);
  EXPECT_NEAR(inside[0], 1.7, 1e-12);
  EXPECT_NEAR(inside[1], 1.6, 1e-12);
  EXPECT_NEAR(inside[2], 2.0, 1e-12);
  // Along the edge x = z = 2 (two feature edges in line at y = 1), stopping at the box's corners.
  Vec3 direction{ 0, 0, 0 };
  int edge = -1, on = -1;
  ASSERT_EQ(surface.Feature({ 2.0, 0.7, 2.0 }, &direction, &edge), ModelSurface::FeaturePlace::Curve);
  const Vec3 y{ 0.0, 1.0, 0.0 };
  for (const auto& [length, expected] : { std::pair{ 0.8, 1.5 }, std::pair{ 2.0, 2.0 }, std::pair{ -1.0, 0.0 } })
  {
    const Vec3 along = surface.WalkOnFeature({ 2.0, 0.7, 2.0 }, edge, y, length, &on);
    EXPECT_NEAR(along[0], 2.0, 1e-12) << length;
    EXPECT_NEAR(along[1], expected, 1e-12) << length;
    EXPECT_NEAR(along[2], 2.0, 1e-12) << length;
    EXPECT_NEAR(std::abs(surface.FeatureDirection(on)[1]), 1.0, 1e-12) << length;
  }
  // The same walk told its direction the other way round goes the other way.
  EXPECT_NEAR(surface.WalkOnFeature({ 2.0, 0.7, 2.0 }, edge, -1.0 * y, 0.5, &on)[1], 0.2, 1e-12);
}

TEST(SurfaceSliding, APointAtAFeatureCornerStays)
{
  // Three sliding points following the box's features: one inside a face, one on an edge, one at a corner.
  // The corner has no edge to walk along: it stays, whatever its unknowns, and its unknowns get no gradient
  // (reading a feature edge for it read before the edges' array: a garbage tangent, results that differed
  // from run to run).
  const HexahedralMesh box = BoxHexMesh(2, 2, 2);
  const ModelSurface surface(BoundarySurface(box, box.points));
  std::vector<Vec3> at = { { 1.2, 0.7, 2.0 }, { 2.0, 0.7, 2.0 }, { 2.0, 2.0, 2.0 }, { 1.0, 1.0, 1.0 } };
  ASSERT_EQ(surface.Feature(at[2]), ModelSurface::FeaturePlace::Corner);
  SurfaceSliding sliding(surface, { 0, 1, 2 }, { { 3 }, { 3 }, { 3 } });
  std::vector<double> uv(6, 1.0);
  sliding.Anchor(at, uv.data());
  for (double u : uv)
    EXPECT_EQ(u, 0.0);
  for (int round = 0; round < 2; ++round) // the first anchoring decides the roles; a second keeps them
  {
    const std::vector<double> moves = { 0.1, 0.05, 0.1, 0.0, 0.3, -0.2 };
    std::vector<Vec3> placed = at;
    sliding.Place(moves.data(), placed);
    EXPECT_GT(Norm(placed[0] - at[0]), 0.05) << round;      // slides on the face
    EXPECT_NEAR(placed[1][0], 2.0, 1e-12) << round;          // along the edge x = z = 2
    EXPECT_NEAR(placed[1][2], 2.0, 1e-12) << round;
    EXPECT_NE(placed[1][1], at[1][1]) << round;
    EXPECT_EQ(placed[2][0], 2.0) << round;                   // the corner stays
    EXPECT_EQ(placed[2][1], 2.0) << round;
    EXPECT_EQ(placed[2][2], 2.0) << round;
    std::vector<Vec3> gradient(4, Vec3{ 1.0, 1.0, 1.0 });
    std::vector<double> g(6, -1.0);
    sliding.TangentGradient(gradient, g.data());
    EXPECT_EQ(g[4], 0.0) << round;
    EXPECT_EQ(g[5], 0.0) << round;
    sliding.Anchor(placed, uv.data());
    at = placed;
  }
}

TEST(ModelSurface, ShortFeatureCurvesAreNotFeatures)
{
  // The box's edges are feature curves of length 2 (each two feature edges in line): kept when the shortest
  // feature asked for is shorter, smooth when it is longer.
  const HexahedralMesh box = BoxHexMesh(2, 2, 2);
  const SurfaceMesh model = BoundarySurface(box, box.points);
  const ModelSurface kept(model, 1.9), dropped(model, 2.1);
  EXPECT_EQ(kept.Feature({ 2.0, 0.7, 2.0 }), ModelSurface::FeaturePlace::Curve);
  EXPECT_EQ(kept.Feature({ 2.0, 2.0, 2.0 }), ModelSurface::FeaturePlace::Corner);
  EXPECT_EQ(dropped.Feature({ 2.0, 0.7, 2.0 }), ModelSurface::FeaturePlace::Smooth);
  EXPECT_EQ(dropped.Feature({ 2.0, 2.0, 2.0 }), ModelSurface::FeaturePlace::Smooth);
}

TEST(HexOnModel, AnInvertedHexahedronIsNamedWithWhereItLies)
{
  // A box mapped to itself but for the middle point of its top face, placed near the bottom: the quads at it
  // fold on the model, and with the boundary held and no untangling the padding hexahedra on them stay
  // inverted. The error says how many, how many of them have a face on the surface (these four), where the worst
  // is and what its scaled Jacobian is.
  const HexahedralMesh box = BoxHexMesh(4, 4, 4);
  std::vector<Vec3> at = box.points;
  auto id = [](int i, int j, int k) { return i + 5 * (j + 5 * k); };
  at[id(2, 2, 4)] = { 2.0, 2.0, 0.5 };
  HexOnModelOptions options;
  options.slideBoundary = false;
  options.untangleRounds = 0;
  options.improveSweeps = 0;
  try
  {
    CarryHexMeshToModel(box, at, BoundarySurface(box, box.points), options);
    ADD_FAILURE() << "a folded boundary gave a hex mesh";
  }
  catch (const InputError& e)
  {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind("4 of 160 hexahedra stay inverted in the model after 0 rounds of untangling and 0 sweeps "
                "improving the worst (4 of them with a face on the model's surface); the worst, hexahedron ", 0), 0u) << text;
    EXPECT_NE(text.find("has scaled Jacobian -"), std::string::npos) << text;
  }
}

TEST(HexOnModel, BadInputIsNamed)
{
  const HexahedralMesh box = BoxHexMesh(2, 2, 2);
  std::vector<Vec3> at = box.points;
  at[0][1] = NAN;
  EXPECT_THROW(CarryHexMeshToModel(box, at, BoundarySurface(box, box.points)), InputError);
  EXPECT_THROW(CarryHexMeshToModel(HexahedralMesh{}, {}, SurfaceMesh{}), InputError);
  std::vector<Vec3> mirrored = box.points;
  for (Vec3& p : mirrored)
    p[0] = -p[0];
  try
  {
    CarryHexMeshToModel(box, mirrored, BoundarySurface(box, mirrored));
    ADD_FAILURE() << "a turned-over boundary was accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("turned over"), std::string::npos) << e.what();
  }
}
