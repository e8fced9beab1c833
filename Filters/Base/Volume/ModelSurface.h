// The model's surface as the hex mesh's boundary points slide on it: the closest point of the surface to a
// point (an AABB tree of its triangles), each triangle's normal, and its sharp features (edges whose two
// triangles meet at more than kFeatureAngleDegrees): a point on one slides along it (the closest point of the
// feature edges, their own AABB tree), a point at a feature corner stays.
#pragma once

#include "Mesh/SurfaceMesh.h"

#include <memory>

namespace polycube
{

constexpr double kFeatureAngleDegrees = 30.0;

class ModelSurface
{
public:
  // `model`: closed, outward oriented; polygons are fanned. Throws InputError when it has no triangle.
  explicit ModelSurface(const SurfaceMesh& model);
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

private:
  struct Data;
  std::unique_ptr<Data> D;
};

} // namespace polycube
