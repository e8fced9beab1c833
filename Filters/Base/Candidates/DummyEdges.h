// Dummy vertices and edges (thesis 4.2.5): every polycube edge extended past each end along its axis until it
// first hits a face or an edge of the polycube, inside or outside the solid. The solver keeps each dummy edge
// at least 1 long and its dummy vertex on the plane of the face it hit.
#pragma once

#include "Polycube/Polycube.h"

#include <vector>

namespace polycube
{

struct DummyVertex
{
  int corner = -1;   // the edge end the dummy edge starts from
  int edge = -1;     // the polycube edge that was extended
  int axis = -1;     // of the dummy edge (the extended edge's axis)
  int sign = 0;      // +1 or -1: direction from the corner to the dummy vertex along `axis`
  int face = -1;     // the face hit (its normal is along `axis`)
  int onEdge = -1;   // the polycube edge the hit lies on (the face's boundary), or -1 inside the face
  Vec3 position{ 0, 0, 0 };
  double length = 0; // of the dummy edge
};

// With an AABB tree (CGAL) over the faces, cut into rectangles: near-linear in the number of edges.
std::vector<DummyVertex> ComputeDummies(const Polycube& pc);
// Every face for every ray: the reference for tests.
std::vector<DummyVertex> ComputeDummiesBruteForce(const Polycube& pc);

} // namespace polycube
