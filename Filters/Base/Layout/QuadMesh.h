// The quad mesh of a polycube's surface (thesis computeQuadMesh), on the unit grid of an integer polycube or
// on the coarsest grid made by the planes through the corners' distinct coordinates.
#pragma once

#include "Polycube/Polycube.h"

#include <array>
#include <vector>

namespace polycube
{

enum class GridMode : int
{
  UnitGrid = 0,     // every unit square of every face (corners must have integer coordinates)
  CornerPlanes = 1, // the grid lines are the distinct corner coordinates along each axis (any polycube)
  Graded = 2        // the corner planes, each interval between them cut into equal cells of at most one
                    // unit (any polycube; on an integer polycube exactly the unit grid)
};

struct QuadMesh
{
  std::vector<Vec3> points;               // same space as the polycube's corner positions
  std::vector<std::array<int, 4>> quads;  // counter-clockwise seen from outside
  std::vector<int> quadFace;              // the polycube face each quad lies on
};

// Corner positions are read as given (grid coordinates for the filters). Throws InputError when UnitGrid is
// asked of a polycube with non-integer corners, when a face loop is not axis-aligned, or when the result is
// not a closed, welded quad surface (an invalid polycube).
QuadMesh BuildQuadMesh(const Polycube& polycube, GridMode mode);

} // namespace polycube
