// The polycube structure as it travels between the filters (port 0 of PolycubeExtract and of every later
// filter): corners as points, edges as lines, face loops as polygons, with the arrays of
// PolycubeArrayNames.h; optionally the candidate pairs (VoronoiAdjacency), dummy edges and plane guards
// (DummyEdges).
// Private to the module (not wrapped).
#ifndef PolycubeStructure_h
#define PolycubeStructure_h

#include "Candidates/CandidatePairs.h"
#include "Candidates/DummyEdges.h"
#include "Candidates/PlaneGuards.h"
#include "Polycube/GridMapping.h"
#include "Polycube/Polycube.h"

#include <string>
#include <vector>

class vtkPolyData;

struct PolycubeStructure
{
  polycube::Polycube cube;                    // corner positions and face coordinates in grid coordinates
  polycube::GridMapping grid;                 // world = origin + spacing * grid
  std::vector<polycube::Vec3> inputGrid;      // the input polycube's grid positions (empty: = current)
  std::vector<polycube::CandidatePair> pairs; // written as ElementType 3 cells when not empty
  std::vector<polycube::DummyVertex> dummies; // ElementType 4 cells and PointKind 1 points when not empty
  std::vector<polycube::PlaneGuard> guards;   // ElementType 5 cells (two PointKind 2 points each)
  std::vector<std::string> warnings;          // the Warnings field array

  // Reads a structure written by Write (or a later filter that keeps its arrays). Throws
  // polycube::InputError naming the missing array when `input` is not a polycube structure, or naming the
  // cell when its arrays are inconsistent.
  void Read(vtkPolyData* input);
  // Replaces the geometry, point, cell and field data of `output`; points in world coordinates.
  void Write(vtkPolyData* output) const;
};

// Points on the structure's polycube (grid coordinates), each with its face (-1: not on the surface), placed on
// its input polycube (world coordinates; a point without a face is only converted): the InputPolycubePoint
// array vtkQuadGrid and vtkHexGrid write, where vtkLayoutTransfer and vtkHexTransfer start from. `unlocated`:
// the points that fell in no triangle of their face (the nearest used).
std::vector<polycube::Vec3> InputPolycubePlaces(const PolycubeStructure& structure,
  const std::vector<polycube::Vec3>& gridPoints, const std::vector<int>& pointFace, int& unlocated);

#endif
