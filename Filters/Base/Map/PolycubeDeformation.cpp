#include "Map/PolycubeDeformation.h"

#include "Common/Error.h"
#include "Common/UnionFind.h"
#include "Map/ChartLabeling.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <set>
#include <utility>

namespace polycube
{

namespace
{
// Per axis, the plane class of every point: points of one chart triangle of that axis are one class.
std::vector<int> PlaneClasses(const SurfaceMesh& mesh, const std::vector<int>& labels, int axis, int& classes)
{
  UnionFind sets(mesh.points.size());
  for (size_t t = 0; t < mesh.polygons.size(); ++t)
    if (LabelAxis(labels[t]) == axis)
      for (int k = 1; k < 3; ++k)
        sets.Union(mesh.polygons[t][k], mesh.polygons[t][0]);
  std::vector<int> classOf(mesh.points.size(), -1), classOfRoot(mesh.points.size(), -1);
  classes = 0;
  for (size_t p = 0; p < mesh.points.size(); ++p)
  {
    int& c = classOfRoot[sets.Find(static_cast<int>(p))];
    if (c < 0)
      c = classes++;
    classOf[p] = c;
  }
  return classOf;
}

// A triangle that would become a line: its three points share a plane class of an axis other than its own.
bool Degenerate(const std::vector<int>& triangle, int label, const std::vector<int> classOf[3])
{
  for (int axis = 0; axis < 3; ++axis)
    if (axis != LabelAxis(label) && classOf[axis][triangle[0]] == classOf[axis][triangle[1]] &&
      classOf[axis][triangle[0]] == classOf[axis][triangle[2]])
      return true;
  return false;
}
} // namespace

std::vector<int> FlippedTriangles(const SurfaceMesh& polycube, const std::vector<int>& labels)
{
  std::vector<int> flipped;
  for (size_t t = 0; t < polycube.polygons.size(); ++t)
  {
    const int axis = LabelAxis(labels[t]), u = (axis + 1) % 3, v = (axis + 2) % 3;
    const Vec3& a = polycube.points[polycube.polygons[t][0]];
    const Vec3 e1 = polycube.points[polycube.polygons[t][1]] - a, e2 = polycube.points[polycube.polygons[t][2]] - a;
    const double area = e1[u] * e2[v] - e1[v] * e2[u]; // (u, v, axis) right-handed: > 0 faces +axis
    if (!((labels[t] % 2 == 0 ? area : -area) > 0))
      flipped.push_back(static_cast<int>(t));
  }
  return flipped;
}

PolycubeDeformation DeformToPolycube(const SurfaceMesh& triangles, const std::vector<int>& labels)
{
  if (labels.size() != triangles.polygons.size())
    throw InputError(Message("the labeling has ", labels.size(), " labels for ", triangles.polygons.size(),
      " triangles"));
  for (size_t t = 0; t < labels.size(); ++t)
  {
    if (labels[t] < 0 || labels[t] >= kChartLabels)
      throw InputError(Message("triangle ", t, " has label ", labels[t], ", outside 0..5"));
    if (triangles.polygons[t].size() != 3)
      throw InputError(Message("cell ", t, " is not a triangle"));
  }
  PolycubeDeformation result;
  result.model = triangles;
  result.label = labels;
  // Split the triangles that would collapse onto a line; a centroid belongs to its triangle's chart alone.
  std::vector<int> classOf[3];
  int classes[3] = { 0, 0, 0 };
  for (int axis = 0; axis < 3; ++axis)
    classOf[axis] = PlaneClasses(result.model, result.label, axis, classes[axis]);
  const size_t originalTriangles = result.model.polygons.size();
  for (size_t t = 0; t < originalTriangles; ++t)
  {
    const std::vector<int> tri = result.model.polygons[t];
    if (!Degenerate(tri, result.label[t], classOf))
      continue;
    const int c = static_cast<int>(result.model.points.size());
    result.model.points.push_back((1.0 / 3.0) *
      (result.model.points[tri[0]] + result.model.points[tri[1]] + result.model.points[tri[2]]));
    result.model.polygons[t] = { tri[0], tri[1], c };
    result.model.polygons.push_back({ tri[1], tri[2], c });
    result.model.polygons.push_back({ tri[2], tri[0], c });
    result.label.push_back(result.label[t]);
    result.label.push_back(result.label[t]);
    ++result.splitTriangles;
  }
  // Per axis: one unknown per plane class, least squares on the edge vectors.
  const SurfaceMesh& model = result.model;
  std::set<std::pair<int, int>> edgeSet;
  for (const auto& tri : model.polygons)
    for (int k = 0; k < 3; ++k)
      edgeSet.insert(std::minmax(tri[k], tri[(k + 1) % 3]));
  result.polycube = model;
  for (int axis = 0; axis < 3; ++axis)
  {
    int n = 0;
    const std::vector<int> cls = PlaneClasses(model, result.label, axis, n);
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (const auto& [i, j] : edgeSet)
    {
      const int a = cls[i], b = cls[j];
      if (a == b)
        continue;
      const double d = model.points[i][axis] - model.points[j][axis];
      entries.push_back({ a, a, 1.0 });
      entries.push_back({ b, b, 1.0 });
      entries.push_back({ a, b, -1.0 });
      entries.push_back({ b, a, -1.0 });
      rhs[a] += d;
      rhs[b] -= d;
    }
    for (size_t p = 0; p < model.points.size(); ++p)
    {
      entries.push_back({ cls[p], cls[p], kAnchorWeight });
      rhs[cls[p]] += kAnchorWeight * model.points[p][axis];
    }
    Eigen::SparseMatrix<double> system(n, n);
    system.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
    if (solver.info() != Eigen::Success)
      throw InputError(Message("the deformation's system along ", AxisName(axis), " could not be factored"));
    const Eigen::VectorXd x = solver.solve(rhs);
    for (size_t p = 0; p < model.points.size(); ++p)
      result.polycube.points[p][axis] = x[cls[p]];
  }
  result.flipped = static_cast<int>(FlippedTriangles(result.polycube, result.label).size());
  return result;
}

} // namespace polycube
