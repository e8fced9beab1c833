#include "Map/Untangle.h"

#include "Common/FoldoverEnergy.h"
#include "Map/PolycubeDeformation.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace polycube
{

namespace
{
using Point2 = std::array<double, 2>;

double Orient(const Point2& a, const Point2& b, const Point2& p)
{
  return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
}

// A point's two coordinates in the plane of a chart of `label`, (u, +-v) with u, v the next axes, so that a
// triangle facing the label's direction turns counter-clockwise (FlippedTriangles' convention).
Point2 InChartPlane(const Vec3& p, int label)
{
  const int axis = LabelAxis(label);
  return { p[(axis + 1) % 3], (label % 2 == 0 ? 1.0 : -1.0) * p[(axis + 2) % 3] };
}

// The inverse of InChartPlane: sets p's two coordinates off the chart's axis.
void SetInChartPlane(Vec3& p, int label, const Point2& q)
{
  const int axis = LabelAxis(label);
  p[(axis + 1) % 3] = q[0];
  p[(axis + 2) % 3] = (label % 2 == 0 ? 1.0 : -1.0) * q[1];
}

// The convex polygon `poly` cut to the side of a -> b where Orient > 0 (Sutherland-Hodgman, one edge).
std::vector<Point2> ClipLeftOf(const std::vector<Point2>& poly, const Point2& a, const Point2& b)
{
  std::vector<Point2> out;
  for (size_t i = 0; i < poly.size(); ++i)
  {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % poly.size()];
    const double op = Orient(a, b, p), oq = Orient(a, b, q);
    if (op > 0)
      out.push_back(p);
    if ((op > 0) != (oq > 0) && op != oq)
    {
      const double s = op / (op - oq);
      out.push_back({ p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]) });
    }
  }
  return out;
}

// The area centroid of a convex polygon (its vertex mean when it has no area).
Point2 Centroid(const std::vector<Point2>& poly)
{
  double area = 0.0, cx = 0.0, cy = 0.0;
  for (size_t i = 0; i < poly.size(); ++i)
  {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % poly.size()];
    const double cross = p[0] * q[1] - q[0] * p[1];
    area += cross;
    cx += (p[0] + q[0]) * cross;
    cy += (p[1] + q[1]) * cross;
  }
  if (area == 0.0)
  {
    Point2 mean{ 0.0, 0.0 };
    for (const Point2& p : poly)
      mean = { mean[0] + p[0] / poly.size(), mean[1] + p[1] / poly.size() };
    return mean;
  }
  return { cx / (3.0 * area), cy / (3.0 * area) };
}
} // namespace

std::vector<int> UntangleCharts(SurfaceMesh& polycube, const std::vector<int>& labels,
  const std::vector<char>& movable, int sweeps)
{
  std::vector<std::vector<int>> around(polycube.points.size());
  for (size_t t = 0; t < polycube.polygons.size(); ++t)
    for (int p : polycube.polygons[t])
      around[p].push_back(static_cast<int>(t));
  std::vector<int> flipped = FlippedTriangles(polycube, labels);
  for (int sweep = 0; sweep < sweeps && !flipped.empty(); ++sweep)
  {
    std::vector<int> candidates;
    for (int t : flipped)
      for (int p : polycube.polygons[t])
        if (movable[p])
          candidates.push_back(p);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    bool moved = false;
    for (int p : candidates)
    {
      const int label = labels[around[p].front()];
      auto flat = [&](int q) { return InChartPlane(polycube.points[q], label); };
      // The kernel, from a box around the ring: each triangle (p, a, b) wants p left of a -> b.
      double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
      for (int t : around[p])
        for (int q : polycube.polygons[t])
          for (int k = 0; k < 2; ++k)
          {
            lo[k] = std::min(lo[k], flat(q)[k]);
            hi[k] = std::max(hi[k], flat(q)[k]);
          }
      std::vector<Point2> kernel{ { lo[0], lo[1] }, { hi[0], lo[1] }, { hi[0], hi[1] }, { lo[0], hi[1] } };
      for (int t : around[p])
      {
        const auto& tri = polycube.polygons[t];
        const int k = static_cast<int>(std::find(tri.begin(), tri.end(), p) - tri.begin());
        kernel = ClipLeftOf(kernel, flat(tri[(k + 1) % 3]), flat(tri[(k + 2) % 3]));
        if (kernel.size() < 3)
          break;
      }
      if (kernel.size() < 3)
        continue; // no place inside its ring: not fixable by this vertex alone
      SetInChartPlane(polycube.points[p], label, Centroid(kernel));
      moved = true;
    }
    flipped = FlippedTriangles(polycube, labels);
    if (!moved)
      break;
  }
  return flipped;
}

namespace
{
constexpr int kFoldoverRounds = 100;
constexpr int kLbfgsIterations = 60;

// One triangle of the problem: its points' unknowns (-1: fixed) and its reference shape's inverse.
struct FoldoverTriangle
{
  std::array<int, 3> point;
  std::array<int, 3> unknown;
  double sInv[2][2];
  double weight;
};

struct FoldoverProblem
{
  std::vector<FoldoverTriangle> triangles;
  std::vector<double> fixed; // 2 per point: the flat coordinates of every point (unknowns' start values)
  double eps = 1.0;

  // The point's flat coordinates in `x` (unknowns) or `fixed`.
  Point2 At(const FoldoverTriangle& t, int k, const std::vector<double>& x) const
  {
    const int u = t.unknown[k];
    return u >= 0 ? Point2{ x[2 * u], x[2 * u + 1] } : Point2{ fixed[2 * t.point[k]], fixed[2 * t.point[k] + 1] };
  }

  void Jacobian(const FoldoverTriangle& t, const std::vector<double>& x, double j[2][2]) const
  {
    const Point2 a = At(t, 0, x), b = At(t, 1, x), c = At(t, 2, x);
    const double e[2][2] = { { b[0] - a[0], c[0] - a[0] }, { b[1] - a[1], c[1] - a[1] } };
    for (int r = 0; r < 2; ++r)
      for (int q = 0; q < 2; ++q)
        j[r][q] = e[r][0] * t.sInv[0][q] + e[r][1] * t.sInv[1][q];
  }

  double MinDet(const std::vector<double>& x) const
  {
    double least = 1e300;
    for (const FoldoverTriangle& t : triangles)
    {
      double j[2][2];
      Jacobian(t, x, j);
      least = std::min(least, j[0][0] * j[1][1] - j[0][1] * j[1][0]);
    }
    return least;
  }

  // The energy at `x`, and its gradient into `g` when given.
  double Energy(const std::vector<double>& x, std::vector<double>* g) const
  {
    if (g)
      std::fill(g->begin(), g->end(), 0.0);
    double total = 0.0;
    for (const FoldoverTriangle& t : triangles)
    {
      double j[2][2];
      Jacobian(t, x, j);
      const double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
      const double frob = j[0][0] * j[0][0] + j[0][1] * j[0][1] + j[1][0] * j[1][0] + j[1][1] * j[1][1];
      const FoldoverTerm term = FoldoverEnergy<2>(frob, det, eps, t.weight);
      total += term.energy;
      if (!g)
        continue;
      const double cof[2][2] = { { j[1][1], -j[1][0] }, { -j[0][1], j[0][0] } }; // d det / d J
      double dj[2][2];
      for (int r = 0; r < 2; ++r)
        for (int q = 0; q < 2; ++q)
          dj[r][q] = t.weight * ((1.0 - kFoldoverAreaWeight) *
                                      (2.0 * j[r][q] - term.shape * term.chiPrime * cof[r][q]) / term.chi +
                                  kFoldoverAreaWeight * (2.0 * det - term.area * term.chiPrime) * cof[r][q] / term.chi);
      // J = E S^-1 with E's columns b - a and c - a: dE = dJ S^-T.
      double de[2][2];
      for (int r = 0; r < 2; ++r)
        for (int q = 0; q < 2; ++q)
          de[r][q] = dj[r][0] * t.sInv[q][0] + dj[r][1] * t.sInv[q][1];
      const double grad[3][2] = { { -de[0][0] - de[0][1], -de[1][0] - de[1][1] }, { de[0][0], de[1][0] },
        { de[0][1], de[1][1] } };
      for (int k = 0; k < 3; ++k)
        if (t.unknown[k] >= 0)
        {
          (*g)[2 * t.unknown[k]] += grad[k][0];
          (*g)[2 * t.unknown[k] + 1] += grad[k][1];
        }
    }
    return total;
  }
};

} // namespace

std::vector<int> UntangleChartsFoldoverFree(SurfaceMesh& polycube, const std::vector<int>& labels,
  const std::vector<char>& movable, const SurfaceMesh& reference, const std::vector<int>& chartOf)
{
  std::vector<int> flipped = FlippedTriangles(polycube, labels);
  if (flipped.empty())
    return flipped;
  const int charts = 1 + *std::max_element(chartOf.begin(), chartOf.end());
  std::vector<char> tangled(charts, 0);
  for (int t : flipped)
    tangled[chartOf[t]] = 1;
  std::vector<std::vector<int>> members(charts);
  for (size_t t = 0; t < polycube.polygons.size(); ++t)
    if (tangled[chartOf[t]])
      members[chartOf[t]].push_back(static_cast<int>(t));
  // Each tangled chart alone (its unknowns are its own inner points): the outline's area over the reference
  // area scales the chart's reference shapes, so det J = 1 is the chart's mean area.
  for (int chart = 0; chart < charts; ++chart)
  {
    if (!tangled[chart])
      continue;
    FoldoverProblem problem;
    problem.fixed.assign(2 * polycube.points.size(), 0.0);
    std::vector<int> unknownOf(polycube.points.size(), -1);
    std::vector<double> x;
    double outline = 0.0, referenceArea = 0.0;
    const int label = labels[members[chart].front()];
    for (int t : members[chart])
    {
      const auto& tri = polycube.polygons[t];
      Point2 q[3];
      for (int k = 0; k < 3; ++k)
      {
        q[k] = InChartPlane(polycube.points[tri[k]], label);
        problem.fixed[2 * tri[k]] = q[k][0];
        problem.fixed[2 * tri[k] + 1] = q[k][1];
        if (movable[tri[k]] && unknownOf[tri[k]] < 0)
        {
          unknownOf[tri[k]] = static_cast<int>(x.size() / 2);
          x.push_back(q[k][0]);
          x.push_back(q[k][1]);
        }
      }
      outline += 0.5 * Orient(q[0], q[1], q[2]);
      referenceArea += 0.5 * Norm(Cross(reference.points[tri[1]] - reference.points[tri[0]],
                                        reference.points[tri[2]] - reference.points[tri[0]]));
    }
    if (x.empty() || !(outline > 0) || !(referenceArea > 0))
      continue; // nothing to move, or an outline turning the wrong way: no unfolded map of it exists
    const double scale = std::sqrt(outline / referenceArea);
    for (int t : members[chart])
    {
      const auto& tri = polycube.polygons[t];
      // The reference triangle in a frame of its own plane, counter-clockwise, scaled.
      const Vec3 e1 = reference.points[tri[1]] - reference.points[tri[0]];
      const Vec3 e2 = reference.points[tri[2]] - reference.points[tri[0]];
      const double l1 = Norm(e1), area2 = Norm(Cross(e1, e2));
      if (!(l1 > 0) || !(area2 > 1e-14 * l1 * l1))
        continue; // a degenerate reference shape: its triangle is left out of the energy
      const double x2 = Dot(e1, e2) / l1, y2 = area2 / l1;
      const double s[2][2] = { { scale * l1, scale * x2 }, { 0.0, scale * y2 } };
      const double det = s[0][0] * s[1][1];
      FoldoverTriangle ft;
      ft.point = { tri[0], tri[1], tri[2] };
      ft.unknown = { unknownOf[tri[0]], unknownOf[tri[1]], unknownOf[tri[2]] };
      ft.sInv[0][0] = s[1][1] / det;
      ft.sInv[0][1] = -s[0][1] / det;
      ft.sInv[1][0] = 0.0;
      ft.sInv[1][1] = s[0][0] / det;
      ft.weight = 0.5 * det;
      problem.triangles.push_back(ft);
    }
    RunFoldoverRounds(problem, x, kFoldoverRounds, kLbfgsIterations, 0, [](int, double) {});
    for (size_t p = 0; p < polycube.points.size(); ++p)
      if (unknownOf[p] >= 0)
        SetInChartPlane(polycube.points[p], label, { x[2 * unknownOf[p]], x[2 * unknownOf[p] + 1] });
  }
  return FlippedTriangles(polycube, labels);
}

} // namespace polycube
