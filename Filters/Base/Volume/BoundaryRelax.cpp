#include "Volume/BoundaryRelax.h"

#include "Common/Error.h"
#include "Common/FoldoverEnergy.h"
#include "Common/ParallelFor.h"
#include "Volume/SurfaceSliding.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace polycube
{

namespace
{
constexpr int kLbfgsIterations = 60;
constexpr int kStallRounds = 20;
constexpr double kShapeSettled = 1e-4;
constexpr size_t kCornersPerJob = 4096;

// One quad corner: its point, the next and the previous point of the quad (the two sides, right-handed about
// the outward normal), and its target side lengths.
struct QuadCorner
{
  std::array<int, 3> point;
  int quad;
  double length[2];
  double weight;
};

// The unknowns: 2 per sliding point. J maps the target corner (two sides at a right angle) to the model's:
// |J|^2 = |e1|^2 / l1^2 + |e2|^2 / l2^2, det J = n . (e1 x e2) / (l1 l2), n the surface's normal closest to
// the corner's quad's centre where the round started (not at the corner's point: on a sharp feature that is
// either side's).
struct QuadCornerEnergy
{
  std::vector<QuadCorner> corners;
  SurfaceSliding* sliding = nullptr;
  const ModelSurface* surface = nullptr;
  std::vector<Vec3> base;
  const std::vector<BoundaryQuad>* quads = nullptr;
  std::vector<Vec3> normal; // per quad, at the round's start
  double eps = 1.0;
  mutable std::vector<Vec3> at;
  mutable std::vector<double> cornerEnergy;
  mutable std::vector<std::array<Vec3, 3>> cornerGradient;
  mutable std::vector<Vec3> pointGradient;

  void Positions(const std::vector<double>& x) const
  {
    at = base;
    sliding->Place(x.data(), at);
  }

  // The round starts where the points are: their anchors, normals and fixed positions.
  void Anchor(std::vector<double>& x)
  {
    base = at;
    normal.resize(quads->size());
    for (size_t q = 0; q < quads->size(); ++q)
    {
      const auto& points = (*quads)[q].points;
      const Vec3 centre = 0.25 * (at[points[0]] + at[points[1]] + at[points[2]] + at[points[3]]);
      int triangle = 0;
      surface->Closest(centre, &triangle);
      normal[q] = surface->Normal(triangle);
    }
    sliding->Anchor(at, x.data());
  }

  double One(const QuadCorner& c, std::array<Vec3, 3>* grad) const
  {
    const Vec3 e1 = at[c.point[1]] - at[c.point[0]], e2 = at[c.point[2]] - at[c.point[0]];
    const Vec3& n = normal[c.quad];
    const double l1 = c.length[0], l2 = c.length[1];
    const double det = Dot(n, Cross(e1, e2)) / (l1 * l2);
    const double frob = Dot(e1, e1) / (l1 * l1) + Dot(e2, e2) / (l2 * l2);
    const FoldoverTerm term = FoldoverEnergy<2>(frob, det, eps, c.weight);
    if (grad)
    {
      const double dFrob = c.weight * (1.0 - kFoldoverAreaWeight) / term.chi;
      const double dDet = c.weight * ((1.0 - kFoldoverAreaWeight) * -term.shape / term.chi * term.chiPrime +
        kFoldoverAreaWeight * (2.0 * det - term.area * term.chiPrime) / term.chi);
      const Vec3 g1 = (2.0 * dFrob / (l1 * l1)) * e1 + (dDet / (l1 * l2)) * Cross(e2, n);
      const Vec3 g2 = (2.0 * dFrob / (l2 * l2)) * e2 + (dDet / (l1 * l2)) * Cross(n, e1);
      (*grad)[0] = -1.0 * (g1 + g2);
      (*grad)[1] = g1;
      (*grad)[2] = g2;
    }
    return term.energy;
  }

  double Energy(const std::vector<double>& x, std::vector<double>* g) const
  {
    Positions(x);
    cornerEnergy.resize(corners.size());
    if (g)
      cornerGradient.resize(corners.size());
    ParallelFor((corners.size() + kCornersPerJob - 1) / kCornersPerJob, [&](size_t job) {
      const size_t end = std::min(corners.size(), (job + 1) * kCornersPerJob);
      for (size_t i = job * kCornersPerJob; i < end; ++i)
        cornerEnergy[i] = One(corners[i], g ? &cornerGradient[i] : nullptr);
    });
    double total = 0.0; // in a fixed order: the same sum on any number of threads
    for (double e : cornerEnergy)
      total += e;
    if (!g)
      return total;
    pointGradient.assign(at.size(), Vec3{ 0, 0, 0 });
    for (size_t i = 0; i < corners.size(); ++i)
      for (int k = 0; k < 3; ++k)
        pointGradient[corners[i].point[k]] = pointGradient[corners[i].point[k]] + cornerGradient[i][k];
    g->assign(x.size(), 0.0);
    sliding->TangentGradient(pointGradient, g->data());
    return total;
  }

  double MinDet(const std::vector<double>& x) const
  {
    Positions(x);
    double least = INFINITY;
    for (const QuadCorner& c : corners)
    {
      const Vec3 e1 = at[c.point[1]] - at[c.point[0]], e2 = at[c.point[2]] - at[c.point[0]];
      least = std::min(least, Dot(normal[c.quad], Cross(e1, e2)) / (c.length[0] * c.length[1]));
    }
    return least;
  }
};

double QuadArea(const std::array<int, 4>& q, const std::vector<Vec3>& points)
{
  return 0.5 * Norm(Cross(points[q[2]] - points[q[0]], points[q[3]] - points[q[1]]));
}
} // namespace

BoundaryRelaxResult RelaxBoundaryOnModel(const std::vector<BoundaryQuad>& quads, const std::vector<Vec3>& reference,
  std::vector<Vec3>& model, const ModelSurface& surface, const std::vector<int>& sliding,
  const std::vector<char>& followsFeature, int rounds,
  const std::function<void(int, double)>& progress)
{
  BoundaryRelaxResult result;
  if (quads.empty())
    return result;
  std::vector<int> slot(model.size(), -1);
  std::vector<char> onQuad(model.size(), 0);
  for (const auto& q : quads)
    for (int p : q.points)
      onQuad[p] = 1;
  for (size_t s = 0; s < sliding.size(); ++s)
  {
    if (!onQuad[sliding[s]])
      throw std::logic_error("a sliding point is not on a boundary quad");
    slot[sliding[s]] = static_cast<int>(s);
  }
  // The targets: polycube lengths in the model's unit of area, no shorter than a hundredth of the mean side
  // (two planes a rounding apart make sides of no length, Volume/HexUntangle).
  double polycubeArea = 0.0, modelArea = 0.0, sideSum = 0.0;
  for (const auto& q : quads)
  {
    polycubeArea += QuadArea(q.points, reference);
    modelArea += QuadArea(q.points, model);
    for (int k = 0; k < 4; ++k)
      sideSum += Norm(reference[q.points[(k + 1) % 4]] - reference[q.points[k]]);
  }
  if (!(polycubeArea > 0) || !(modelArea > 0))
    throw InputError("the hex mesh's boundary quads have no area in polycube space or on the model");
  const double scale = std::sqrt(modelArea / polycubeArea);
  const double shortest = 0.01 * sideSum / (4.0 * quads.size());
  std::vector<std::vector<int>> neighbours(sliding.size());
  QuadCornerEnergy energy;
  for (size_t qi = 0; qi < quads.size(); ++qi)
    for (int k = 0; k < 4; ++k)
    {
      const auto& q = quads[qi];
      QuadCorner c;
      c.quad = static_cast<int>(qi);
      c.point = { q.points[k], q.points[(k + 1) % 4], q.points[(k + 3) % 4] };
      for (int side = 0; side < 2; ++side)
        c.length[side] = scale * std::max(Norm(reference[c.point[side + 1]] - reference[c.point[0]]), shortest);
      c.weight = c.length[0] * c.length[1] / 4.0;
      if (slot[c.point[0]] >= 0)
        for (int side = 1; side < 3; ++side)
          neighbours[slot[c.point[0]]].push_back(c.point[side]);
      if (slot[c.point[0]] >= 0 || slot[c.point[1]] >= 0 || slot[c.point[2]] >= 0)
        energy.corners.push_back(c);
    }
  SurfaceSliding slide(surface, sliding, std::move(neighbours), followsFeature);
  energy.sliding = &slide;
  energy.surface = &surface;
  energy.quads = &quads;
  energy.at = model;
  std::vector<double> x(2 * sliding.size(), 0.0);
  energy.Anchor(x);
  result.leastBefore = energy.MinDet(x);
  if (sliding.empty() || energy.corners.empty() || rounds == 0)
  {
    result.leastAfter = result.leastBefore;
    return result;
  }
  result.rounds =
    RunSlidingFoldoverRounds(energy, x, rounds, kLbfgsIterations, kStallRounds, kShapeSettled, progress).rounds;
  model = energy.at;
  energy.Anchor(x); // the normals where the points ended
  result.leastAfter = energy.MinDet(x);
  return result;
}

} // namespace polycube
