// The model's surface as the hex mesh's boundary points slide on it: the closest point of the surface to a
// point (an AABB tree of its triangles), each triangle's normal, walks on the surface (straight across each
// triangle, turned about each edge crossed), and its sharp features (edges whose two triangles meet at more
// than kFeatureAngleDegrees, on curves long enough): a point may walk along one (through the curve's points,
// stopping at its corners and ends; the closest point of the feature edges from their own AABB tree).
#pragma once

#include "Mesh/SurfaceMesh.h"

#include <memory>

namespace polycube
{

constexpr double kFeatureAngleDegrees = 30.0;

// A unit direction in the plane of the unit normal `n`: the axis least along it, made orthogonal to it (with
// Cross(n, t), a tangent frame that depends on n alone).
Vec3 TangentDirection(const Vec3& n);

class ModelSurface
{
public:
  // `model`: closed, outward oriented; polygons are fanned. A feature curve (feature edges joined where a
  // curve passes through: two meet turning by less than 60 degrees) shorter than `shortestFeature` is no
  // feature: finer than the hex mesh, its points slide over it. Throws InputError when it has no triangle.
  explicit ModelSurface(const SurfaceMesh& model, double shortestFeature = 0.0);
  ~ModelSurface();
  ModelSurface(const ModelSurface&) = delete;
  ModelSurface& operator=(const ModelSurface&) = delete;

  // The surface's closest point to `p`; `triangle` (when not null) gets the triangle it lies on.
  Vec3 Closest(const Vec3& p, int* triangle = nullptr) const;
  // The same, faster from a place on the surface near `p` (`near` on triangle `nearTriangle`): the search
  // skips what lies farther than it.
  Vec3 Closest(const Vec3& p, const Vec3& near, int nearTriangle, int* triangle = nullptr) const;
  // The unit outward normal of a triangle of Closest.
  Vec3 Normal(int triangle) const;
  // Whether `p`, a point on the surface, lies on a sharp feature edge (within a relative 1e-9 of the
  // surface's size).
  bool OnFeature(const Vec3& p) const { return Feature(p) != FeaturePlace::Smooth; }
  enum class FeaturePlace
  {
    Smooth, // on no feature edge
    Curve,  // inside a feature edge, or where two meet turning by less than 60 degrees: it may slide along
    Corner  // where three or more feature edges meet, or two turning more: it stays
  };
  // Where `p`, a point on the surface, lies; on a curve, `direction` gets the unit direction along it and
  // `edge` a feature edge it lies on.
  FeaturePlace Feature(const Vec3& p, Vec3* direction = nullptr, int* edge = nullptr) const;
  // The closest point to `p` of the feature edges, from a place on them near it (`near`, on feature edge
  // `nearEdge`); `edge` gets the feature edge it lies on.
  Vec3 ClosestOnFeature(const Vec3& p, const Vec3& near, int nearEdge, int* edge) const;
  // A feature edge's unit direction.
  Vec3 FeatureDirection(int edge) const;
  // Where a walk on the surface ends: from `from` on `triangle`, straight ahead for the length of `move` (in
  // the triangle's plane), its direction turned about each edge it crosses into the next triangle's plane
  // (a straightest path); it stops at an edge of one or more than two triangles. `endTriangle` gets the
  // triangle it ends on. Unlike the closest point of a moved place, two walks end apart (no corner of the
  // surface draws a region of places onto itself).
  Vec3 WalkOnSurface(const Vec3& from, int triangle, const Vec3& move, int* endTriangle) const;
  // Where a walk along the sharp features ends: from `from` on feature edge `edge`, `length` (signed, along
  // `direction`) along the feature curve, through its points where two edges meet turning by less than 60
  // degrees, stopping at a corner or a curve's end. `endEdge` gets the feature edge it ends on.
  Vec3 WalkOnFeature(const Vec3& from, int edge, const Vec3& direction, double length, int* endEdge) const;

private:
  struct Data;
  std::unique_ptr<Data> D;
};

} // namespace polycube
