#include "Volume/SurfaceSliding.h"

#include "Common/ParallelFor.h"

#include <algorithm>
#include <cmath>

namespace polycube
{

namespace
{
constexpr double kSlideTurnCosine = 0.5; // a sliding point's surface (or feature) turns by 60 degrees at most a round
constexpr double kSlideReach = 0.25;     // of its shortest edge: how far a sliding point moves in a round
constexpr size_t kPointsPerJob = 4096;
} // namespace

SurfaceSliding::SurfaceSliding(
  const ModelSurface& surface, std::vector<int> points, std::vector<std::vector<int>> neighbours)
  : Surface(surface)
  , Points(std::move(points))
  , Neighbours(std::move(neighbours))
  , Anchors(Points.size())
  , Normals(Points.size())
  , Triangles(Points.size(), -1)
  , OnCurve(Points.size(), 0)
  , Reach(Points.size(), 0.0)
{
}

void SurfaceSliding::Anchor(const std::vector<Vec3>& at, double* uv)
{
  for (size_t s = 0; s < Points.size(); ++s)
  {
    const Vec3& now = at[Points[s]];
    Vec3 p;
    if (!Anchored) // where each point starts: on the surface, on a feature or (not given) at a corner
    {
      int edge = -1;
      OnCurve[s] = Surface.Feature(now, nullptr, &edge) != ModelSurface::FeaturePlace::Smooth;
      if (OnCurve[s])
        Triangles[s] = edge;
    }
    if (OnCurve[s])
    {
      int edge = Triangles[s];
      p = Anchored ? Surface.ClosestOnFeature(now, Anchors[s][0], Triangles[s], &edge) : now;
      Triangles[s] = edge;
      Vec3 direction = Surface.FeatureDirection(edge);
      if (Surface.Feature(p, &direction) == ModelSurface::FeaturePlace::Corner)
        direction = { 0, 0, 0 }; // at a corner: it stays this round
      Anchors[s] = { p, direction, Vec3{ 0, 0, 0 } };
      Normals[s] = direction;
    }
    else
    {
      int triangle = 0;
      p = Triangles[s] < 0 ? Surface.Closest(now, &triangle) : Surface.Closest(now, Anchors[s][0], Triangles[s], &triangle);
      const Vec3 n = Surface.Normal(triangle);
      Triangles[s] = triangle;
      // A tangent direction: the axis least along the normal, made orthogonal to it.
      int least = 0;
      for (int a = 1; a < 3; ++a)
        if (std::abs(n[a]) < std::abs(n[least]))
          least = a;
      Vec3 e{ 0, 0, 0 };
      e[least] = 1.0;
      Vec3 t1 = e - Dot(e, n) * n;
      t1 = (1.0 / Norm(t1)) * t1;
      Anchors[s] = { p, t1, Cross(n, t1) };
      Normals[s] = n;
    }
    // Far enough to even out its quads, not so far as to reach another part of the surface (across a thin
    // part of the model).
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
      double a = uv[2 * s], b = OnCurve[s] ? 0.0 : uv[2 * s + 1];
      const double length = std::sqrt(a * a + b * b);
      if (length > Reach[s])
      {
        a *= Reach[s] / length;
        b *= Reach[s] / length;
      }
      if (OnCurve[s])
      {
        int edge = -1;
        const Vec3 moved = Surface.ClosestOnFeature(p + a * t1, p, Triangles[s], &edge);
        at[Points[s]] = std::abs(Dot(Surface.FeatureDirection(edge), Normals[s])) >= kSlideTurnCosine ? moved : p;
      }
      else
      {
        int triangle = 0;
        const Vec3 moved = Surface.Closest(p + a * t1 + b * t2, p, Triangles[s], &triangle);
        at[Points[s]] = Dot(Surface.Normal(triangle), Normals[s]) >= kSlideTurnCosine ? moved : p;
      }
    }
  });
}

} // namespace polycube
