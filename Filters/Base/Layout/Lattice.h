// The grid a mesh of the polycube is built on (quads on its surface, hexahedra inside), in one of three
// modes: per axis the coordinate of every grid line, and every corner's grid-line indices. Every mode is the
// same integer computation (the unit grid of a renumbered polycube) mapped back, so meshes on any mode have
// the same layout: it depends only on the order of the planes.
#pragma once

#include "Polycube/Polycube.h"

#include <array>
#include <cstdint>
#include <vector>

namespace polycube
{

enum class GridMode : int
{
  UnitGrid = 0,     // every unit of the grid (corners must have integer coordinates)
  CornerPlanes = 1, // the grid lines are the distinct corner coordinates along each axis (any polycube)
  Graded = 2        // the corner planes, each interval between them cut into equal cells of at most one
                    // unit (any polycube; on an integer polycube exactly the unit grid)
};

// The modes' names, in enum order (the filters' GridMode property: its check and PrintSelf).
inline const std::vector<const char*> kGridModeNames{ "UnitGrid", "CornerPlanes", "Graded" };

// The meshes' default: any polycube, and the unit grid on an integer one.
constexpr GridMode kDefaultGridMode = GridMode::Graded;

struct PolycubeLattice
{
  std::array<int64_t, 3> size{ 0, 0, 0 };     // cells per axis
  std::vector<double> lines[3];               // per axis: the coordinate of grid line 0..size
  std::vector<std::array<int64_t, 3>> corner; // per polycube corner: its grid-line indices

  // The position of grid point (i, j, k), in the polycube's space. On a corner plane it is the plane's
  // coordinate exactly.
  Vec3 Point(int64_t i, int64_t j, int64_t k) const { return { this->lines[0][i], this->lines[1][j], this->lines[2][k] }; }
};

// Throws InputError when UnitGrid is asked of a polycube with non-integer corners, when a loop is not
// axis-aligned or a corner is off its face's plane, or when the grid would exceed 2^21 - 1 lines per axis.
// `cellSize` (Graded only): the largest cell, in the polycube's units (1: the unit grid's).
PolycubeLattice MakeLattice(const Polycube& polycube, GridMode mode, double cellSize = 1.0);

} // namespace polycube
