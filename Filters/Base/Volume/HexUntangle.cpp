#include "Volume/HexUntangle.h"

#include "Common/Error.h"
#include "Common/FoldoverEnergy.h"
#include "Common/ParallelFor.h"
#include "Volume/HexQuality.h"
#include "Volume/SurfaceSliding.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace polycube
{

namespace
{
constexpr int kLbfgsIterations = 60;
// Once nothing is folded, fewer a round: shaping is held back by how far the sliding points may move in a round
// (Volume/SurfaceSliding), not by the minimization inside it, so more, shorter rounds reach the same shapes
// sooner (polycube-eval's B12: 117 s for a worst scaled Jacobian of 0.32 with 60, 41 s for 0.35 with 20; 10
// stopped at 100 rounds with 0.21; BENCHMARKS.md).
constexpr int kShapingIterations = 20;
constexpr size_t kCornersPerJob = 4096;
// The harmonic extension's relative residual: its points a rounding of the model's size from the exact solve's.
constexpr double kHarmonicTolerance = 1e-12;
// Still folded and no better than its best for this many rounds: given up. Half the default rounds: the worst
// corner falls slowly and not steadily (polycube-eval's buste, its boundary evened out first: a stop after 20
// rounds without a better worst left 150 hexahedra inverted at round 54; without the stop 25 at round 100;
// amogus 27 and 4).
constexpr int kStallRounds = 50;
// Still folded after the rounds asked for, and the worst corner still improving (the stall rule): rounds go on,
// up to this many times as many (polycube-eval's buste: 2 hexahedra still inverted after 100 rounds, none at
// round 160; the rounds' cap is the shaping's, which settles slowly: B20 shapes for all of its 100).
constexpr int kFoldedRoundsFactor = 4;
// Once nothing is folded, shaping stops when a round lowers the energy by less than this (relative): the
// triangles' 1e-5 took 33 s on Data/maps fandisk for a worst scaled Jacobian of 0.25, this 24 s for 0.31.
constexpr double kShapeSettled = 1e-4;

// One hexahedron corner: its point and three neighbours (right-handed), the inverse of its target frame (three
// edges at right angles: a diagonal, kept as its three entries; as a full 3 x 3 matrix its products cost a
// fifth of the hex mesh's time, polycube-eval's B12 36.8 s against 29.8 s, the same points) and its target
// volume.
struct Corner
{
  std::array<int, 4> point;
  std::array<double, 3> inverseLength;
  double weight;
};

// The unknowns: 3 per free point (its model position), 2 per sliding point (its move in the tangent plane at
// its anchor, the place where the round started).
struct CornerEnergy
{
  std::vector<Corner> corners;
  std::vector<Vec3> base;          // every point's position; free and sliding ones are overwritten from x
  std::vector<int> freePoint;      // unknown block k (3 values at 3k) moves this point
  SurfaceSliding* sliding = nullptr; // the sliding points, or none
  size_t freeValues = 0;           // 3 * freePoint.size(); sliding unknowns follow, 2 each
  double eps = 1.0;
  // Per evaluation: positions, and per corner its energy and gradient on its four points, kept so the sums
  // run in a fixed order (the same result on any number of threads).
  mutable std::vector<Vec3> at;
  mutable std::vector<double> cornerEnergy;
  mutable std::vector<std::array<Eigen::Vector3d, 4>> cornerGradient;
  mutable std::vector<Eigen::Vector3d> pointGradient;

  // Each sliding point's anchor is where it is now, its unknowns 0.
  void Anchor(std::vector<double>& x)
  {
    if (sliding)
      sliding->Anchor(at, x.data() + freeValues);
  }

  void Positions(const std::vector<double>& x) const
  {
    at = base;
    for (size_t k = 0; k < freePoint.size(); ++k)
      at[freePoint[k]] = { x[3 * k], x[3 * k + 1], x[3 * k + 2] };
    if (sliding)
      sliding->Place(x.data() + freeValues, at);
  }

  Eigen::Matrix3d Jacobian(const Corner& c) const
  {
    Eigen::Matrix3d j; // E S^-1
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        j(a, k) = (at[c.point[k + 1]][a] - at[c.point[0]][a]) * c.inverseLength[k];
    return j;
  }

  double MinDet(const std::vector<double>& x) const
  {
    Positions(x);
    double least = INFINITY;
    for (const Corner& c : corners)
      least = std::min(least, Jacobian(c).determinant());
    return least;
  }

  double Energy(const std::vector<double>& x, std::vector<double>* g) const
  {
    Positions(x);
    cornerEnergy.resize(corners.size());
    if (g)
      cornerGradient.resize(corners.size());
    const size_t jobs = (corners.size() + kCornersPerJob - 1) / kCornersPerJob;
    ParallelFor(jobs, [&](size_t job) {
      const size_t end = std::min(corners.size(), (job + 1) * kCornersPerJob);
      for (size_t i = job * kCornersPerJob; i < end; ++i)
        cornerEnergy[i] = One(corners[i], g ? &cornerGradient[i] : nullptr);
    });
    double total = 0.0;
    for (double e : cornerEnergy)
      total += e;
    if (!g)
      return total;
    pointGradient.assign(at.size(), Eigen::Vector3d::Zero());
    for (size_t i = 0; i < corners.size(); ++i)
      for (int k = 0; k < 4; ++k)
        pointGradient[corners[i].point[k]] += cornerGradient[i][k];
    g->assign(x.size(), 0.0);
    for (size_t k = 0; k < freePoint.size(); ++k)
      for (int a = 0; a < 3; ++a)
        (*g)[3 * k + a] = pointGradient[freePoint[k]][a];
    if (sliding)
      sliding->TangentGradient(pointGradient, g->data() + freeValues);
    return total;
  }

  double One(const Corner& c, std::array<Eigen::Vector3d, 4>* grad) const
  {
    const Eigen::Matrix3d j = Jacobian(c);
    const double det = j.determinant();
    const FoldoverTerm term = FoldoverEnergy<3>(j.squaredNorm(), det, eps, c.weight);
    if (grad)
    {
      Eigen::Matrix3d cof; // d det / d J
      cof << j(1, 1) * j(2, 2) - j(1, 2) * j(2, 1), j(1, 2) * j(2, 0) - j(1, 0) * j(2, 2),
        j(1, 0) * j(2, 1) - j(1, 1) * j(2, 0), j(0, 2) * j(2, 1) - j(0, 1) * j(2, 2),
        j(0, 0) * j(2, 2) - j(0, 2) * j(2, 0), j(0, 1) * j(2, 0) - j(0, 0) * j(2, 1),
        j(0, 1) * j(1, 2) - j(0, 2) * j(1, 1), j(0, 2) * j(1, 0) - j(0, 0) * j(1, 2),
        j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0);
      const double chi = term.chi, chiPrime = term.chiPrime, f = term.shape, h = term.area;
      const Eigen::Matrix3d dj = c.weight *
        ((1.0 - kFoldoverAreaWeight) * (2.0 * j / term.shapeScale - (2.0 / 3.0) * f / chi * chiPrime * cof) +
          kFoldoverAreaWeight * (2.0 * det - h * chiPrime) / chi * cof);
      // J = E S^-1: dE = dJ S^-T, column k of dJ times the k-th inverse length.
      for (int k = 0; k < 3; ++k)
        (*grad)[k + 1] = dj.col(k) * c.inverseLength[k];
      (*grad)[0] = -(*grad)[1] - (*grad)[2] - (*grad)[3];
    }
    return term.energy;
  }
};
} // namespace

void HarmonicHexExtension(const HexahedralMesh& topology, const std::vector<char>& movable, std::vector<Vec3>& model)
{
  std::vector<int> unknown(model.size(), -1);
  int n = 0;
  for (size_t p = 0; p < model.size(); ++p)
    if (movable[p])
      unknown[p] = n++;
  if (n == 0)
    return;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
  auto edge = [&](int a, int b) {
    for (const auto& [from, to] : { std::pair{ a, b }, std::pair{ b, a } })
    {
      const int i = unknown[from];
      if (i < 0)
        continue;
      entries.push_back({ i, i, 1.0 });
      if (unknown[to] >= 0)
        entries.push_back({ i, unknown[to], -1.0 });
      else
        for (int c = 0; c < 3; ++c)
          rhs(i, c) += model[to][c];
    }
  };
  for (const auto& hex : topology.hexahedra)
    for (const auto& [a, b] : kHexEdges)
      edge(hex[a], hex[b]);
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  // Conjugate gradients, not a factorization: the Cholesky factor of a 3D grid's Laplacian fills in (a box of
  // 34^3 points: 13.9 s factored, 0.29 s here, the points 1e-8 apart; BENCHMARKS.md).
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver;
  solver.setTolerance(kHarmonicTolerance);
  solver.compute(laplacian);
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
    throw InputError(Message("the hex mesh's harmonic extension did not converge (residual ", solver.error(),
      " after ", solver.iterations(), " iterations; an inner part without boundary?)"));
  for (size_t p = 0; p < model.size(); ++p)
    if (unknown[p] >= 0)
      model[p] = { x(unknown[p], 0), x(unknown[p], 1), x(unknown[p], 2) };
}

UntangleResult UntangleHexMesh(const HexahedralMesh& reference, const std::vector<char>& movable, double scale,
  std::vector<Vec3>& model, int rounds, const ModelSurface* surface, const std::vector<int>& sliding,
  const std::vector<char>& followsFeature, const std::function<void(int, double)>& progress,
  const std::vector<double>* hexWeight)
{
  UntangleResult result;
  CornerEnergy energy;
  energy.base = model;
  std::vector<char> moves(model.size(), 0);
  std::vector<double> x;
  for (size_t p = 0; p < model.size(); ++p)
    if (movable[p])
    {
      energy.freePoint.push_back(static_cast<int>(p));
      x.insert(x.end(), model[p].begin(), model[p].end());
      moves[p] = 1;
    }
  energy.freeValues = x.size();
  std::unique_ptr<SurfaceSliding> slide;
  if (surface && !sliding.empty())
  {
    std::vector<int> slot(model.size(), -1);
    for (size_t k = 0; k < sliding.size(); ++k)
    {
      if (moves[sliding[k]])
        throw std::logic_error("a sliding point is also free");
      moves[sliding[k]] = 1;
      slot[sliding[k]] = static_cast<int>(k);
    }
    x.resize(x.size() + 2 * sliding.size(), 0.0);
    std::vector<std::vector<int>> neighbours(sliding.size());
    for (const auto& hex : reference.hexahedra)
      for (int c = 0; c < 8; ++c)
        for (int n : kHexCornerNeighbours[c])
          if (slot[hex[c]] >= 0)
            neighbours[slot[hex[c]]].push_back(hex[n]);
    slide = std::make_unique<SurfaceSliding>(*surface, sliding, std::move(neighbours), followsFeature);
    energy.sliding = slide.get();
  }
  // Target edges no shorter than a hundredth of the mean edge (of the mean ring edge, 0-1-2-3 and 4-7-6-5 of
  // each hexahedron, the verticals not counted): two planes of the polycube a rounding apart
  // (two charts of one plane, coordinates 1e-18 apart) make a lattice layer of no thickness, which the model
  // should give one, and a padding layer over it has edges of no length.
  double edgeSum = 0.0;
  for (const auto& hex : reference.hexahedra)
    for (int c = 0; c < 8; ++c)
      edgeSum += Norm(reference.points[hex[kHexCornerNeighbours[c][0]]] - reference.points[hex[c]]);
  const double shortestTarget = 0.01 * edgeSum / std::max<size_t>(1, 8 * reference.hexahedra.size());
  if (!(shortestTarget > 0))
    throw InputError("the hex mesh has no extent in polycube space");
  for (size_t h = 0; h < reference.hexahedra.size(); ++h)
  {
    const auto& hex = reference.hexahedra[h];
    for (int c = 0; c < 8; ++c)
    {
      Corner corner;
      corner.point = { hex[c], hex[kHexCornerNeighbours[c][0]], hex[kHexCornerNeighbours[c][1]],
        hex[kHexCornerNeighbours[c][2]] };
      Vec3 edge[3];
      for (int k = 0; k < 3; ++k)
        edge[k] = reference.points[corner.point[k + 1]] - reference.points[corner.point[0]];
      if (!(moves[corner.point[0]] || moves[corner.point[1]] || moves[corner.point[2]] || moves[corner.point[3]]))
        continue; // a constant of the energy
      // The target: a right angle between every two edges, each of its polycube length (the padding layer's
      // hexahedra are not boxes in polycube space, but should be in the model).
      const Eigen::Vector3d lengths(scale * std::max(Norm(edge[0]), shortestTarget),
        scale * std::max(Norm(edge[1]), shortestTarget), scale * std::max(Norm(edge[2]), shortestTarget));
      for (int k = 0; k < 3; ++k)
        corner.inverseLength[k] = 1.0 / lengths[k];
      corner.weight = lengths.prod() / 8.0 * (hexWeight ? (*hexWeight)[h] : 1.0);
      energy.corners.push_back(corner);
    }
  }
  if (x.empty() || energy.corners.empty())
  {
    result.smallestCorner = energy.corners.empty() ? INFINITY : energy.MinDet(x);
    return result;
  }
  energy.at = model;
  energy.Anchor(x);
  // Each round after the first starts the sliding points from where they are.
  const FoldoverRounds run =
    RunSlidingFoldoverRounds(energy, x, rounds, kLbfgsIterations, kStallRounds, kShapeSettled, progress,
      kShapingIterations, kFoldedRoundsFactor * rounds);
  result.rounds = run.rounds;
  result.smallestCorner = run.least;
  model = energy.at;
  return result;
}

} // namespace polycube
