#include "Volume/SurfaceSliding.h"

#include "Common/ParallelFor.h"

#include <algorithm>
#include <cmath>

namespace polycube
{

namespace
{
constexpr double kSlideReach = 0.25;     // of its shortest edge: how far a sliding point moves in a round
constexpr size_t kPointsPerJob = 4096;
} // namespace

SurfaceSliding::SurfaceSliding(const ModelSurface& surface, std::vector<int> points,
  std::vector<std::vector<int>> neighbours, const std::vector<char>& followsFeature)
  : Surface(surface)
  , Points(std::move(points))
  , Neighbours(std::move(neighbours))
  , Anchors(Points.size())
  , Triangles(Points.size(), -1)
  , Places(Points.size(), ModelSurface::FeaturePlace::Smooth)
  , Follows(Points.size(), 1)
  , Reach(Points.size(), 0.0)
{
  if (!followsFeature.empty())
    for (size_t s = 0; s < Points.size(); ++s)
      Follows[s] = followsFeature[static_cast<size_t>(Points[s])];
}

void SurfaceSliding::Anchor(const std::vector<Vec3>& at, double* uv)
{
  for (size_t s = 0; s < Points.size(); ++s)
  {
    const Vec3& now = at[Points[s]];
    Vec3 p;
    if (!Anchored) // where each point starts: on the surface, on a feature or at a corner of the features
    {
      int edge = -1;
      if (Follows[s])
        Places[s] = Surface.Feature(now, nullptr, &edge);
      if (Places[s] == ModelSurface::FeaturePlace::Curve)
        Triangles[s] = edge;
    }
    if (Places[s] == ModelSurface::FeaturePlace::Corner)
    {
      // A corner has no edge to walk along (the caller's tolerance may have missed it): it stays, its
      // unknowns without effect. Reading a feature edge for it read before the edges' array, garbage that
      // made the hex untangling differ from run to run (polycube-eval's buste: 0 or 7 inverted).
      p = Anchored ? Anchors[s][0] : now;
      Anchors[s] = { p, Vec3{ 0, 0, 0 }, Vec3{ 0, 0, 0 } };
    }
    else if (Places[s] == ModelSurface::FeaturePlace::Curve)
    {
      int edge = Triangles[s];
      p = Anchored ? Surface.ClosestOnFeature(now, Anchors[s][0], Triangles[s], &edge) : now;
      Triangles[s] = edge;
      // At a corner (or a feature's end) the point may go back along the edge it came by: one that stayed
      // there for good would collapse its edge with the next point to arrive.
      Vec3 direction = Surface.FeatureDirection(edge);
      Surface.Feature(p, &direction);
      Anchors[s] = { p, direction, Vec3{ 0, 0, 0 } };
    }
    else
    {
      int triangle = 0;
      p = Triangles[s] < 0 ? Surface.Closest(now, &triangle) : Surface.Closest(now, Anchors[s][0], Triangles[s], &triangle);
      const Vec3 n = Surface.Normal(triangle);
      Triangles[s] = triangle;
      const Vec3 t1 = TangentDirection(n);
      Anchors[s] = { p, t1, Cross(n, t1) };
    }
    // Far enough to even out its quads, not so far as to pass a neighbour (along a feature, where each is
    // between two others) or to turn its quads over in a round.
    double shortest = INFINITY;
    for (int q : Neighbours[s])
      shortest = std::min(shortest, Norm(at[q] - p));
    Reach[s] = kSlideReach * shortest;
    uv[2 * s] = uv[2 * s + 1] = 0.0;
  }
  Anchored = true;
}

void SurfaceSliding::Place(const double* uv, std::vector<Vec3>& at) const
{
  ParallelFor((Points.size() + kPointsPerJob - 1) / kPointsPerJob, [&](size_t job) {
    const size_t end = std::min(Points.size(), (job + 1) * kPointsPerJob);
    for (size_t s = job * kPointsPerJob; s < end; ++s)
    {
      const auto& [p, t1, t2] = Anchors[s];
      const ModelSurface::FeaturePlace place = Places[s];
      double a = uv[2 * s], b = place == ModelSurface::FeaturePlace::Curve ? 0.0 : uv[2 * s + 1];
      const double length = std::sqrt(a * a + b * b);
      if (length > Reach[s])
      {
        a *= Reach[s] / length;
        b *= Reach[s] / length;
      }
      int on = -1;
      if (place == ModelSurface::FeaturePlace::Corner)
        at[Points[s]] = p;
      else if (place == ModelSurface::FeaturePlace::Curve)
        at[Points[s]] = Surface.WalkOnFeature(p, Triangles[s], t1, a, &on);
      else
        at[Points[s]] = Surface.WalkOnSurface(p, Triangles[s], a * t1 + b * t2, &on);
    }
  });
}

} // namespace polycube
