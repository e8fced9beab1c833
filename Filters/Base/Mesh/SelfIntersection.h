// Whether a closed, oriented surface intersects itself (two cells that cross, overlap or touch anywhere
// but along the edges and corners they share): such a surface bounds no valid volume, whatever its
// cells look like one by one. Exact predicates (CGAL), so the answer does not depend on rounding.
#pragma once

#include "Mesh/SurfaceMesh.h"

#include <optional>
#include <utility>

namespace polycube
{

// The first intersecting pair of cells (smallest ids, lower first), or nothing. The mesh must be closed,
// manifold and consistently oriented (CheckClosedManifold); polygon cells may be non-convex.
std::optional<std::pair<int, int>> FindSelfIntersection(const SurfaceMesh& mesh);

} // namespace polycube
