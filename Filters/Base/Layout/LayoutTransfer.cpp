#include "Layout/LayoutTransfer.h"

#include "Common/Error.h"
#include "Polycube/PolycubeSurface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polycube
{

namespace
{

using Point2 = std::array<double, 2>;

Point2 InPlane(const Vec3& p, int axis)
{
  return { p[(axis + 1) % 3], p[(axis + 2) % 3] };
}

double Cross2(const Point2& o, const Point2& a, const Point2& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Barycentric coordinates of p in triangle abc (2D); false for a degenerate triangle.
bool Barycentric(const Point2& p, const Point2& a, const Point2& b, const Point2& c, std::array<double, 3>& w)
{
  const double area = Cross2(a, b, c);
  if (area == 0.0 || !std::isfinite(area))
    return false;
  w[0] = Cross2(p, b, c) / area;
  w[1] = Cross2(a, p, c) / area;
  w[2] = 1.0 - w[0] - w[1];
  return true;
}

// The closest point of segment ab to p, as the parameter along it.
double SegmentParameter(const Point2& p, const Point2& a, const Point2& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1], length2 = dx * dx + dy * dy;
  if (length2 == 0.0)
    return 0.0;
  return std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2, 0.0, 1.0);
}

// The closest point of triangle abc to p: its barycentric coordinates and the distance.
double Closest(const Point2& p, const Point2& a, const Point2& b, const Point2& c, std::array<double, 3>& w)
{
  if (Barycentric(p, a, b, c, w) && w[0] >= 0 && w[1] >= 0 && w[2] >= 0)
    return 0.0;
  const Point2* v[3] = { &a, &b, &c };
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 3; ++e)
  {
    const Point2& s = *v[e];
    const Point2& t = *v[(e + 1) % 3];
    const double k = SegmentParameter(p, s, t);
    const double x = s[0] + k * (t[0] - s[0]) - p[0], y = s[1] + k * (t[1] - s[1]) - p[1];
    const double d = std::sqrt(x * x + y * y);
    if (d < best)
    {
      best = d;
      w = { 0, 0, 0 };
      w[e] = 1.0 - k;
      w[(e + 1) % 3] = k;
    }
  }
  return best;
}

} // namespace

FaceLocator::FaceLocator(const SurfaceMesh& surface, const std::vector<int>& cellFace, const std::vector<int>& faceAxis)
  : Faces(faceAxis.size())
{
  for (size_t f = 0; f < faceAxis.size(); ++f)
    this->Faces[f].axis = faceAxis[f];
  for (size_t c = 0; c < surface.polygons.size(); ++c)
  {
    const int f = c < cellFace.size() ? cellFace[c] : -1;
    if (f < 0 || f >= static_cast<int>(this->Faces.size()))
      continue;
    FaceIndex& face = this->Faces[static_cast<size_t>(f)];
    const auto& polygon = surface.polygons[c];
    for (size_t k = 1; k + 1 < polygon.size(); ++k)
    {
      Triangle t;
      t.points = { polygon[0], polygon[k], polygon[k + 1] };
      t.cell = static_cast<int>(c);
      t.a = InPlane(surface.points[static_cast<size_t>(t.points[0])], face.axis);
      t.b = InPlane(surface.points[static_cast<size_t>(t.points[1])], face.axis);
      t.c = InPlane(surface.points[static_cast<size_t>(t.points[2])], face.axis);
      face.triangles.push_back(t);
    }
  }
  for (FaceIndex& face : this->Faces)
  {
    if (face.triangles.empty())
      continue;
    double u0 = INFINITY, u1 = -INFINITY, w0 = INFINITY, w1 = -INFINITY;
    for (const Triangle& t : face.triangles)
      for (const Point2* p : { &t.a, &t.b, &t.c })
      {
        u0 = std::min(u0, (*p)[0]);
        u1 = std::max(u1, (*p)[0]);
        w0 = std::min(w0, (*p)[1]);
        w1 = std::max(w1, (*p)[1]);
      }
    // About two triangles per bucket.
    const double side = std::max({ u1 - u0, w1 - w0, 1e-300 });
    const int n = std::clamp(static_cast<int>(std::sqrt(face.triangles.size() / 2.0)) + 1, 1, 512);
    face.cellSize = side / n;
    face.u0 = u0;
    face.w0 = w0;
    face.nu = std::clamp(static_cast<int>((u1 - u0) / face.cellSize) + 1, 1, 513);
    face.nw = std::clamp(static_cast<int>((w1 - w0) / face.cellSize) + 1, 1, 513);
    face.buckets.assign(static_cast<size_t>(face.nu * face.nw), {});
    for (size_t i = 0; i < face.triangles.size(); ++i)
    {
      const Triangle& t = face.triangles[i];
      const auto bucket = [&](double v, double origin, int count) {
        return std::clamp(static_cast<int>((v - origin) / face.cellSize), 0, count - 1);
      };
      const int i0 = bucket(std::min({ t.a[0], t.b[0], t.c[0] }), face.u0, face.nu);
      const int i1 = bucket(std::max({ t.a[0], t.b[0], t.c[0] }), face.u0, face.nu);
      const int j0 = bucket(std::min({ t.a[1], t.b[1], t.c[1] }), face.w0, face.nw);
      const int j1 = bucket(std::max({ t.a[1], t.b[1], t.c[1] }), face.w0, face.nw);
      for (int j = j0; j <= j1; ++j)
        for (int k = i0; k <= i1; ++k)
          face.buckets[static_cast<size_t>(k + face.nu * j)].push_back(static_cast<int>(i));
    }
  }
}

FaceLocator::Location FaceLocator::Locate(int f, const Vec3& point) const
{
  if (f < 0 || f >= static_cast<int>(this->Faces.size()) || this->Faces[static_cast<size_t>(f)].triangles.empty())
    throw InputError(Message("face ", f, " has no triangle to locate a point in"));
  const FaceIndex& face = this->Faces[static_cast<size_t>(f)];
  const Point2 p = InPlane(point, face.axis);
  // Inside within a relative tolerance (points on triangle edges and face boundaries, rounding).
  const double tolerance = 1e-9;
  Location best;
  best.distance = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Triangle& t, double distance, const std::array<double, 3>& w) {
    if (distance < best.distance)
    {
      best.distance = distance;
      best.points = t.points;
      best.cell = t.cell;
      best.weights = w;
    }
  };
  const int i = static_cast<int>(std::floor((p[0] - face.u0) / face.cellSize));
  const int j = static_cast<int>(std::floor((p[1] - face.w0) / face.cellSize));
  // Its bucket first, then the ones around it (a point on a bucket's border, a rounding away).
  for (int ring = 0; ring <= 1; ++ring)
    for (int dj = -ring; dj <= ring; ++dj)
      for (int di = -ring; di <= ring; ++di)
      {
        if (std::max(std::abs(di), std::abs(dj)) != ring)
          continue;
        const int bi = i + di, bj = j + dj;
        if (bi < 0 || bj < 0 || bi >= face.nu || bj >= face.nw)
          continue;
        for (int t : face.buckets[static_cast<size_t>(bi + face.nu * bj)])
        {
          const Triangle& tri = face.triangles[static_cast<size_t>(t)];
          std::array<double, 3> w;
          if (Barycentric(p, tri.a, tri.b, tri.c, w) && w[0] >= -tolerance && w[1] >= -tolerance &&
            w[2] >= -tolerance)
          {
            for (double& x : w)
              x = std::clamp(x, 0.0, 1.0);
            const double sum = w[0] + w[1] + w[2];
            for (double& x : w)
              x /= sum;
            consider(tri, 0.0, w);
            return best;
          }
        }
      }
  // Not inside any triangle: the nearest one of the face.
  for (const Triangle& tri : face.triangles)
  {
    std::array<double, 3> w;
    const double d = Closest(p, tri.a, tri.b, tri.c, w);
    consider(tri, d, w);
  }
  return best;
}

namespace
{

std::vector<int> FaceAxes(const Polycube& pc)
{
  std::vector<int> axes;
  for (const auto& f : pc.faces)
    axes.push_back(LabelAxis(f.label));
  return axes;
}

void CheckSameStructure(const Polycube& output, const Polycube& input)
{
  if (output.corners.size() != input.corners.size() || output.edges.size() != input.edges.size() ||
    output.faces.size() != input.faces.size())
    throw InputError(Message("the optimised polycube (", output.corners.size(), " corners, ", output.edges.size(),
      " edges, ", output.faces.size(), " faces) and the input polycube (", input.corners.size(), ", ",
      input.edges.size(), ", ", input.faces.size(), ") are not the same polycube"));
  for (size_t f = 0; f < output.faces.size(); ++f)
    if (output.faces[f].loops != input.faces[f].loops || output.faces[f].label != input.faces[f].label)
      throw InputError(Message("face ", f, " has other loops in the optimised polycube than in the input"));
}

// The input polycube's face triangulation with the output's corner positions.
SurfaceMesh OutputTriangles(const Polycube& output, const Polycube& input, std::vector<int>& triangleFace)
{
  CheckSameStructure(output, input);
  SurfaceMesh triangles = PolycubeSurface(input, &triangleFace);
  for (size_t c = 0; c < output.corners.size(); ++c)
    triangles.points[c] = output.corners[c].position;
  return triangles;
}

} // namespace

PolycubeDeformationMap::PolycubeDeformationMap(const Polycube& output, const Polycube& input)
  : Locator(
      [&] {
        std::vector<int> triangleFace;
        SurfaceMesh triangles = OutputTriangles(output, input, triangleFace);
        return FaceLocator(triangles, triangleFace, FaceAxes(output));
      }())
{
  for (const auto& c : input.corners)
    this->InputCorners.push_back(c.position);
}

Vec3 PolycubeDeformationMap::ToInput(int face, const Vec3& point) const
{
  const FaceLocator::Location at = this->Locator.Locate(face, point);
  if (at.distance > 0.0)
    ++this->UnlocatedPoints;
  Vec3 mapped{ 0, 0, 0 };
  for (int k = 0; k < 3; ++k)
    mapped = mapped + at.weights[k] * this->InputCorners[static_cast<size_t>(at.points[k])];
  return mapped;
}

ModelPlacement PlaceOnModel(const std::vector<Vec3>& pointsOnPolycube, const std::vector<int>& pointFace,
  const SurfaceMesh& denseSurface, const std::vector<int>& denseCellFace, const std::vector<int>& faceAxis,
  const std::vector<int>& densePointOfModel, const std::vector<Vec3>& modelPoints)
{
  const FaceLocator locator(denseSurface, denseCellFace, faceAxis);
  ModelPlacement placement;
  placement.points.reserve(pointsOnPolycube.size());
  for (size_t i = 0; i < pointsOnPolycube.size(); ++i)
  {
    const FaceLocator::Location at = locator.Locate(pointFace[i], pointsOnPolycube[i]);
    if (at.distance > 0.0)
    {
      ++placement.unlocated;
      placement.largestDistance = std::max(placement.largestDistance, at.distance);
    }
    Vec3 p{ 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      const int model = densePointOfModel[static_cast<size_t>(at.points[k])];
      if (model < 0 || model >= static_cast<int>(modelPoints.size()))
        throw InputError(Message("dense-surface point ", at.points[k], " is model point ", model, "; the model has ",
          modelPoints.size()));
      p = p + at.weights[k] * modelPoints[static_cast<size_t>(model)];
    }
    placement.points.push_back(p);
  }
  return placement;
}

} // namespace polycube
