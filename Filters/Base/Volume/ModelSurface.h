// The model's surface as the hex mesh's boundary points slide on it: the closest point of the surface to a
// point (an AABB tree of its triangles), each triangle's normal, and its sharp features (edges whose two
// triangles meet at more than kFeatureAngleDegrees), which a sliding point must not leave.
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
  // The unit outward normal of a triangle of Closest.
  Vec3 Normal(int triangle) const;
  // Whether `p`, a point on the surface, lies on a sharp feature edge (within a relative 1e-9 of the
  // surface's size).
  bool OnFeature(const Vec3& p) const;

private:
  struct Data;
  std::unique_ptr<Data> D;
};

} // namespace polycube
