// The exact order of a polycube's planes, which is all its layout depends on: along each axis the distinct
// corner coordinates, sorted, and every corner's coordinates replaced by their ranks 0..k-1. Exact (no
// tolerance: two coordinates are one plane when they are the same number), so counts on the ranks are
// integer computations.
#pragma once

#include "Polycube/Polycube.h"

#include <array>
#include <vector>

namespace polycube
{

struct PlaneRanks
{
  std::vector<double> planes[3];             // per axis: the distinct corner coordinates, ascending
  std::vector<std::array<int, 3>> corner;    // per corner: the ranks of its coordinates

  // A corner's coordinate on `axis`, back from its rank.
  double Coordinate(int axis, int rank) const { return this->planes[axis][rank]; }
};

// Throws InputError when a corner coordinate is not finite, when a corner of a face is not exactly on the
// face's plane, or when a loop edge is not axis-aligned (the structure is then not a polycube).
PlaneRanks RankPlanes(const Polycube& polycube);

// The polycube with every corner coordinate replaced by its rank (and every face coordinate by the rank of
// its plane): an integer polycube with the same layout.
Polycube RankedPolycube(const Polycube& polycube, const PlaneRanks& ranks);

} // namespace polycube
