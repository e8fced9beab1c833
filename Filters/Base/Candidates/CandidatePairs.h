// The candidate alignments of thesis 4.1.2: corners whose 3D Voronoi cells share a face of positive area,
// filtered and assigned to a coordinate. Also the Voronoi diagram's edges, for viewing (figures 4.1, 5.4).
#pragma once

#include "Common/ParameterRange.h"
#include "Polycube/Polycube.h"

#include <utility>
#include <vector>

namespace polycube
{

// Decision where the thesis is ambiguous: it says a pair "can only be aligned along one coordinate" and that
// A' holds the pairs already aligned on at least one coordinate. Read literally, two corners of one face
// (equal on the face's axis) could never attract on another axis, and in 3D those are most of the useful
// alignments. So: a selected pair keeps the coordinates it is level on (A', `alignedAxes`) and attracts on
// its smallest non-zero delta (`axis`), unless it is level on two axes (aligning the third would collapse
// it). One coordinate of attraction per pair, as the thesis says.
enum class PairState : int
{
  Attract = 0,      // in A_x, A_y or A_z: the optimisation tries to align it on `axis` (and keeps alignedAxes)
  Aligned = 1,      // in A' only: level on alignedAxes, kept level, no attraction
  NotChosen = 2,    // internal, level on nothing, but a closer partner took its coordinate
  DroppedEdge = 3,  // the two ends of one polycube edge
  DroppedNeighbour = 4, // both ends are edge-neighbours of one corner (figure 4.2)
  DroppedExternal = 5   // the direction leaves the solid at one of its ends
};
const char* PairStateName(PairState state);

struct CandidatePair
{
  int a = -1, b = -1;        // corners, a < b
  PairState state = PairState::DroppedExternal;
  int axis = -1;             // the coordinate of the smallest non-zero delta (of the attraction when Attract)
  double delta = 0.0;        // |a - b| on `axis`; 0 when axis < 0
  int alignedAxes = 0;       // bit k: equal on coordinate k
};

struct VoronoiResult
{
  std::vector<CandidatePair> pairs; // every Voronoi adjacency, sorted by (a, b)
  int delaunayEdges = 0;            // before dropping zero-area duals
  int zeroAreaDuals = 0;            // Delaunay edges whose Voronoi face has zero area (co-spherical corners)
  std::vector<std::pair<Vec3, Vec3>> voronoiEdges; // clipped to the padded bounding box
};

// The padding of the box the Voronoi edges are clipped to (a fraction of its diagonal): default and range.
constexpr double kDefaultBoxPadding = 0.1;
constexpr ParameterRange kBoxPaddingRange{ 0.0, 10.0 };

// Where the candidate alignments come from: the thesis's Voronoi adjacency (4.1.2), or the order of the
// planes along each axis — every two neighbouring planes (distinct corner coordinates), the alignments
// Voronoi adjacency misses when the corners are far apart across the other axes (the thesis's figure 8.1).
enum class CandidateMode : int
{
  Voronoi = 0,
  PlaneOrder = 1
};
// The candidates of the default alignment method (plane merging).
constexpr CandidateMode kDefaultCandidateMode = CandidateMode::PlaneOrder;

// Corner positions are used as given (grid coordinates for the filters). Deterministic, and independent of
// the order of the corners (up to renumbering) and of a translation.
VoronoiResult ComputeVoronoiPairs(const Polycube& pc, double boxPadding = kDefaultBoxPadding);

// PlaneOrder candidates: per axis and per two neighbouring planes, one Attract pair on that axis (a on the
// lower plane, b on the upper one: the upper plane's corner nearest to the lower plane's first corner),
// delta = the planes' distance. Sorted by (axis, plane). Deterministic.
std::vector<CandidatePair> ComputePlaneOrderPairs(const Polycube& pc);

} // namespace polycube
