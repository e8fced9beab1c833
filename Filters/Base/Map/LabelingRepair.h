// Invalid labelings made valid automatically (issue 25, "repair"): while the charts break a local rule
// (Map/ChartLayout.h), the chart at fault is told not to keep its label — its current label is forbidden on
// its triangles — and the graph cut is solved again; each repair is recorded. The chart at fault: the chart
// with too few segments; the smaller of two opposite neighbours; the smallest chart at a bad corner. Turning
// boundaries are left to the deformation, which straightens them. Forbidding only ever grows, so the rounds
// end: when a triangle has no label left, or after `maxRounds`, the defects that remain are returned (the
// caller's error names the first). RepairStrategy adds other rules, for what this one leaves invalid or maps
// badly (turn caps: a small chart where the whole chart would lose its label).
#pragma once

#include "Map/ChartLabeling.h"
#include "Map/ChartLayout.h"

#include <string>
#include <vector>

namespace polycube
{

constexpr int kDefaultRepairRounds = 20;

// The width of a side strip (RepairStrategy::sideStrips) in rings of triangles from the boundary it parts:
// one ring left strips of slivers whose charts broke the four-segment rule again (CAD part B30 ran out of
// repairs); three give the cut room for charts of their own.
constexpr int kStripRings = 3;

// How far from the defect a chart loses its label under RepairStrategy::nearDefects, in bounding-box
// diagonals: far enough for the cut to put a chart of another label there (a tenth of blub's diagonal is
// about ten rings of its triangles; a twentieth left its fins' defects).
constexpr double kNearDefectRadius = 0.1;

// A turn cap (RepairStrategy::turnCaps) goes where a segment's direction turns by at least this (radians):
// half a polycube face's right-angled corner.
constexpr double kCapTurn = 0.7853981633974483;

struct LabelingRepair
{
  int round = 0;        // 1, 2, ...
  int chart = -1;       // in that round's charts
  int label = -1;       // the label forbidden on its triangles (a cap: the chart's label, which it keeps)
  int triangles = 0;
  std::string why;      // the defect it answers
  bool cap = false;     // a small chart put there (a corner or turn cap), the chart keeping its label
};

struct RepairedLabeling
{
  ChartLabeling labeling;
  Charts charts;
  std::vector<LabelingRepair> repairs;
  std::vector<LabelingDefect> remaining; // the local rules still broken (turning boundaries excepted); empty
                                         // when the labeling is valid
  int turnCaps = 0;                      // the repairs that were turn caps (RepairStrategy::turnCaps)
};

// The labels forbidden per triangle so far (LabelCharts' `forbidden`).
using ForbiddenLabels = std::vector<std::array<bool, kChartLabels>>;

// Other repairs than the rule above, for a labeling it leaves invalid (MapToPolycube tries them then).
struct RepairStrategy
{
  // Two charts of opposite labels that share a boundary: the triangles of both within kStripRings rings of it
  // may take neither label, so the cut puts a strip of a side label between them (a thin plate's rim, a
  // blade's edge).
  bool sideStrips = false;
  // A corner whose charts span two axes only (a pyramid's apex): the triangles within two rings of it may
  // take neither axis's labels, so a small chart of the third axis caps it; the charts there are not blamed
  // for too few segments in that round (the cap gives them their fourth).
  bool cornerCaps = false;
  // Two opposite neighbours or a bad corner: the chart at fault loses its label only on its triangles within
  // kNearDefectRadius (of the bounding-box diagonal, along its edges) of their common boundary or of the
  // corner, not on all of them — a fin's rim blames the whole side of a body, which must keep its label.
  bool nearDefects = false;
  // A chart with two or three segments, where one of them turns (by kCapTurn at least, its direction over a
  // quarter of its length each side, in the chart's plane): the triangles within kStripRings rings of that
  // point may take only the label of the third axis on the chart's side of it, so a small chart of that label
  // splits the segment in two, instead of the whole chart losing its label. A CAD part's triangular rib
  // (polycube-eval's B38): its side's one segment with the body runs along the rib's slanted edge and back
  // down its root; a cap at the rib's top gives it four, where relabelling the side made the part a box.
  bool turnCaps = false;
};

// From `start` (usually LabelCharts' result for the same mesh and options).
RepairedLabeling RepairLabeling(const SurfaceMesh& triangles, const EdgeAdjacency& adjacency,
  const LabelingOptions& options, const ChartLabeling& start, int maxRounds = kDefaultRepairRounds,
  RepairStrategy strategy = RepairStrategy());

// Forbids `chart`'s label on its triangles (charts of `charts`); false when a triangle then has no label left.
bool ForbidChartLabel(const Charts& charts, int chart, ForbiddenLabels& forbidden);

} // namespace polycube
