#include "Map/LabelFlow.h"

#include "Common/Error.h"
#include "Map/ChartLabeling.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace polycube
{

namespace
{
using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

Vector3 ToEigen(const Vec3& v) { return { v[0], v[1], v[2] }; }

// The rotation taking unit vector n on to unit vector g, the smallest; a half turn about an axis normal to n
// (`fallback`, a unit vector in the triangle) when they are opposite.
Matrix3 TurnOnto(const Vector3& n, const Vector3& g, const Vector3& fallback)
{
  const double c = n.dot(g);
  if (c < -1.0 + 1e-12)
    return Eigen::AngleAxisd(M_PI, fallback).toRotationMatrix();
  const Vector3 v = n.cross(g);
  Matrix3 k;
  k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return Matrix3::Identity() + k + k * k / (1.0 + c);
}

// The rotation that best maps edges `from` to edges `to` (weights w), Kabsch by SVD, without reflection.
Matrix3 FitRotation(const Vector3 from[3], const Vector3 to[3], const double w[3])
{
  Matrix3 covariance = Matrix3::Zero();
  for (int k = 0; k < 3; ++k)
    covariance += w[k] * from[k] * to[k].transpose();
  Eigen::JacobiSVD<Matrix3> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 v = svd.matrixV();
  if ((v * svd.matrixU().transpose()).determinant() < 0)
    v.col(2) *= -1.0;
  return v * svd.matrixU().transpose();
}
} // namespace

LabelFlow FlowTowardsLabels(const SurfaceMesh& mesh, const std::vector<int>& labels, int iterations,
  double stopAngle)
{
  const size_t n = mesh.points.size(), triangles = mesh.polygons.size();
  if (labels.size() != triangles)
    throw InputError(Message("the label flow has ", labels.size(), " labels for ", triangles, " triangles"));
  // Per triangle and edge k (from corner k+1 to k+2): half the cotangent of the angle at corner k, kept
  // positive (an obtuse angle's negative weight would make the system indefinite).
  std::vector<std::array<double, 3>> weight(triangles);
  double total = 0.0;
  for (size_t t = 0; t < triangles; ++t)
  {
    const auto& tri = mesh.polygons[t];
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 u = mesh.points[tri[(k + 1) % 3]] - mesh.points[tri[k]];
      const Vec3 v = mesh.points[tri[(k + 2) % 3]] - mesh.points[tri[k]];
      const double sine = Norm(Cross(u, v));
      weight[t][k] = sine > 0 ? 0.5 * Dot(u, v) / sine : 0.0;
      total += std::abs(weight[t][k]);
    }
  }
  const double floor = 1e-3 * total / std::max<size_t>(1, 3 * triangles);
  for (auto& w : weight)
    for (double& x : w)
      x = std::max(x, floor);
  // The system: the Laplacian plus a slight pull of every point to where it is, which fixes the translation
  // without choosing a point.
  const double anchor = 1e-6 * total / std::max<size_t>(1, n);
  std::vector<Eigen::Triplet<double>> entries;
  for (size_t t = 0; t < triangles; ++t)
    for (int k = 0; k < 3; ++k)
    {
      const int i = mesh.polygons[t][(k + 1) % 3], j = mesh.polygons[t][(k + 2) % 3];
      const double w = weight[t][k];
      entries.push_back({ i, i, w });
      entries.push_back({ j, j, w });
      entries.push_back({ i, j, -w });
      entries.push_back({ j, i, -w });
    }
  for (size_t p = 0; p < n; ++p)
    entries.push_back({ static_cast<int>(p), static_cast<int>(p), anchor });
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success)
    throw InputError("the label flow's system could not be factored");

  LabelFlow flow;
  flow.points = mesh.points;
  std::vector<Matrix3> rotation(triangles);
  auto meanAngle = [&]() {
    double sum = 0.0, area = 0.0;
    for (size_t t = 0; t < triangles; ++t)
    {
      const auto& tri = mesh.polygons[t];
      const Vec3 c = Cross(flow.points[tri[1]] - flow.points[tri[0]], flow.points[tri[2]] - flow.points[tri[0]]);
      const double a = Norm(c);
      if (!(a > 0))
        continue;
      sum += a * std::acos(std::clamp(Dot(c, LabelDirection(labels[t])) / a, -1.0, 1.0));
      area += a;
    }
    return area > 0 ? sum / area * 180.0 / M_PI : 0.0;
  };
  flow.meanAngle = meanAngle();
  for (flow.iterations = 0; flow.iterations < iterations && flow.meanAngle > stopAngle; ++flow.iterations)
  {
    for (size_t t = 0; t < triangles; ++t)
    {
      const auto& tri = mesh.polygons[t];
      Vector3 from[3], to[3];
      for (int k = 0; k < 3; ++k)
      {
        const int i = tri[(k + 1) % 3], j = tri[(k + 2) % 3];
        from[k] = ToEigen(mesh.points[j] - mesh.points[i]);
        to[k] = ToEigen(flow.points[j] - flow.points[i]);
      }
      const Matrix3 fit = FitRotation(from, to, weight[t].data());
      Vector3 normal = to[0].cross(to[1]);
      if (!(normal.norm() > 0))
        normal = fit * from[0].cross(from[1]);
      if (!(normal.norm() > 0))
      {
        rotation[t] = fit;
        continue;
      }
      Vector3 edge = to[0].norm() > 0 ? Vector3(to[0].normalized()) : Vector3(fit * from[0].normalized());
      rotation[t] = TurnOnto(normal.normalized(), ToEigen(LabelDirection(labels[t])), edge) * fit;
    }
    Eigen::MatrixXd rhs(n, 3);
    for (size_t p = 0; p < n; ++p)
      rhs.row(p) = anchor * ToEigen(flow.points[p]).transpose();
    for (size_t t = 0; t < triangles; ++t)
      for (int k = 0; k < 3; ++k)
      {
        const int i = mesh.polygons[t][(k + 1) % 3], j = mesh.polygons[t][(k + 2) % 3];
        const Vector3 e = weight[t][k] * (rotation[t] * ToEigen(mesh.points[i] - mesh.points[j]));
        rhs.row(i) += e.transpose();
        rhs.row(j) -= e.transpose();
      }
    const Eigen::MatrixXd x = solver.solve(rhs);
    for (size_t p = 0; p < n; ++p)
      flow.points[p] = { x(p, 0), x(p, 1), x(p, 2) };
    flow.meanAngle = meanAngle();
  }
  return flow;
}

} // namespace polycube
