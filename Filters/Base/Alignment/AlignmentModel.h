// The integer QP of one optimisation step (thesis 4.3), built on a polycube on the grid:
//   min  alpha * sum_corners |v - v_input|^2  +  beta * sum_{attracting pairs} (v_a[axis] - v_b[axis])^2
//   s.t. collinearity of edge ends (4.2.1); every corner of a face on the face's plane (not in the thesis:
//        without it a hole's loop can drift off its face); edge length >= 1 in the current direction
//        (4.2.2); pairs level on an axis stay level, and every alignment kept so far stays (4.2.3);
//        half-space rows against vertex collapse for every attracting pair (4.2.4); dummy edges >= 1 and
//        dummy vertices on their face's plane and on their edge's line (4.2.5); integer coordinates (4.2.6).
// The shape term always measures against the input polycube (`target`), not the previous step.
#pragma once

#include "Candidates/CandidatePairs.h"
#include "Candidates/DummyEdges.h"
#include "Solver/Search/IntegerQP.h"
#include "Polycube/Polycube.h"

#include <array>
#include <string>

#include <vector>

namespace polycube
{

// Two corners kept equal on an axis (an alignment obtained so far, or present in the input).
struct KeptAlignment
{
  int a = -1, b = -1, axis = -1;
  bool operator<(const KeptAlignment& o) const
  {
    return a != o.a ? a < o.a : (b != o.b ? b < o.b : axis < o.axis);
  }
  bool operator==(const KeptAlignment& o) const { return a == o.a && b == o.b && axis == o.axis; }
};

struct AlignmentModelInput
{
  const Polycube* current = nullptr;          // this step's polycube (directions, sides, signs)
  const std::vector<Vec3>* target = nullptr;  // the input polycube's corner positions
  double alpha = 1.0, beta = 0.0;                // weights (the optimiser sets the step's)
  const std::vector<CandidatePair>* pairs = nullptr; // this step's Voronoi pairs (any state)
  std::vector<char> attemptEnabled;           // per pair: attraction and half-space rows used (Attract only)
  const std::vector<DummyVertex>* dummies = nullptr;
  const std::vector<KeptAlignment>* kept = nullptr;
  // Corner pairs that collapsed in an earlier solve of this step: they get the half-space rows of 4.2.4
  // too (without attraction). The thesis guards only attracting pairs; see AlignmentOptimizer.
  const std::vector<std::pair<int, int>>* guards = nullptr;
  bool facePlaneRows = true; // false only to show (in a test) why they are needed
};

struct AlignmentModel
{
  qp::Model model;
  std::vector<std::array<int, 3>> cornerVariable; // per corner: its x, y, z variables
  std::vector<std::vector<int>> pairRows;         // per pair: its half-space rows (indices into model.rows)
  std::vector<int> pairOfRow;                     // per row: the pair whose half-space row it is, or -1
  // Candidate starts for the solver, per variable: the step's polycube on the grid (corners where they are,
  // dummies where their edge meets the face), rounded two ways: each coordinate to its nearest integer,
  // and in order (RoundInOrder). On-grid polycubes are unchanged by both, and every row holds there (the
  // half-space rows are built from these positions). Off the grid, the nearest integers keep the shape
  // (planes a jitter apart merge), rounding in order keeps planes closer than a cell apart (edges and
  // dummies >= 1). The first that satisfies the model is the start (Start()); none may.
  std::vector<std::vector<long long>> starts;
  const std::vector<long long>* Start() const;
};

AlignmentModel BuildAlignmentModel(const AlignmentModelInput& input);

// A relaxation of `m`: its equalities (collinear, plane, level and kept rows), the half-space rows of its
// attempts and the rows named in `named` (sorted), no other row. Whatever it cannot hold, `m` cannot either.
AlignmentModel RelaxToRows(AlignmentModel m, const std::vector<std::string>& named);

// The corners of `pc` rounded to the grid in order: on each axis the distinct corner coordinates, in
// increasing order, go to the nearest integer at least one above the previous one's. Per corner and axis.
std::vector<std::array<long long, 3>> RoundInOrder(const Polycube& pc);

// The integer direction used by the half-space rows of a pair: d scaled so its largest component is 8 and
// rounded (zero components stay zero; d' . d > 0, so both corners stay on their side of the mid-plane).
std::array<int, 3> IntegerDirection(const Vec3& d);

} // namespace polycube
