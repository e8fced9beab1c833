// Points that slide on the model's surface while an energy is minimised (the hex mesh's boundary points in
// Volume/HexUntangle and Volume/BoundaryRelax): each has two unknowns, its move in the tangent plane at its
// anchor (where the round started), and goes there by a straightest walk on the surface
// (ModelSurface::WalkOnSurface); a point on a sharp feature of the model walks along the feature curve instead
// (the first unknown; the second stays 0), stopping at a corner. A move is capped at a quarter of the point's
// shortest edge a round. The walks make each place a continuous function of the unknowns that no two points
// share unless the energy brings them together (the closest point of a moved place, used before, drew every
// place in a region onto a convex vertex or feature bend: two points landed on one and their edge collapsed).
// A point given at a feature corner (ModelSurface::FeaturePlace::Corner) stays where it is.
#pragma once

#include "Common/FoldoverEnergy.h"
#include "Common/Vec3.h"
#include "Volume/ModelSurface.h"

#include <array>
#include <functional>
#include <vector>

namespace polycube
{

class SurfaceSliding
{
public:
  // `points`: the sliding points; `neighbours[s]`: the points points[s] shares an edge with (its reach);
  // `followsFeature` (per point of the mesh; empty: all): a sliding point starting on a sharp feature of the
  // model follows it (else it slides over it as over the smooth surface).
  SurfaceSliding(const ModelSurface& surface, std::vector<int> points, std::vector<std::vector<int>> neighbours,
    const std::vector<char>& followsFeature = {});

  size_t size() const { return Points.size(); }

  // Anchors every sliding point at the closest point of the surface (or, on a feature, of the feature
  // edges) to where it is in `at`, its tangent directions and reach there, and zeroes its two unknowns (uv[2s],
  // uv[2s + 1]). The first call decides which points are on features.
  void Anchor(const std::vector<Vec3>& at, double* uv);
  // Writes every sliding point's place for the unknowns `uv` into `at`.
  void Place(const double* uv, std::vector<Vec3>& at) const;
  // The unknowns' gradient (2 per sliding point, into g) from the points' position gradients: their tangent
  // parts (exact at the anchor).
  template <class Vector3>
  void TangentGradient(const std::vector<Vector3>& pointGradient, double* g) const
  {
    for (size_t s = 0; s < Points.size(); ++s)
      for (int d = 0; d < 2; ++d)
      {
        const Vec3& t = Anchors[s][d + 1]; // (0, 0, 0) for a feature point's second
        const auto& gp = pointGradient[Points[s]];
        g[2 * s + d] = gp[0] * t[0] + gp[1] * t[1] + gp[2] * t[2];
      }
  }

private:
  const ModelSurface& Surface;
  std::vector<int> Points;
  std::vector<std::vector<int>> Neighbours;
  std::vector<std::array<Vec3, 3>> Anchors; // per sliding point: its anchor and two tangent directions
  std::vector<int> Triangles;  // per sliding point: its anchor's triangle, or feature edge (the search's hint)
  // Per sliding point, where it started among the features it may follow (Smooth when it may not): on a Curve
  // it slides along it, at a Corner it stays.
  std::vector<ModelSurface::FeaturePlace> Places;
  std::vector<char> Follows;   // per sliding point: it may (when it starts on one)
  std::vector<double> Reach;
  bool Anchored = false;
};

// Garanzha et al.'s rounds (Common/FoldoverEnergy.h) of an energy whose points slide: before each round but the first,
// `progress(round, least)`, then the points take their places and are anchored there afresh
// (energy.Positions(x), energy.Anchor(x)); at the end energy.at holds the places.
template <class SlidingEnergy>
FoldoverRounds RunSlidingFoldoverRounds(SlidingEnergy& energy, std::vector<double>& x, int rounds, int iterations,
  int stallRounds, double settled, const std::function<void(int, double)>& progress, int shapingIterations = 0,
  int foldedRounds = 0)
{
  const FoldoverRounds run = RunFoldoverRounds(energy, x, rounds, iterations, stallRounds, [&](int round, double least) {
    if (progress)
      progress(round, least);
    energy.Positions(x);
    energy.Anchor(x);
  }, settled, shapingIterations, foldedRounds);
  energy.Positions(x);
  return run;
}

} // namespace polycube
