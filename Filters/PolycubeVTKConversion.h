// Conversions between vtkPolyData and the VTK-free core types. Private to the module (not wrapped).
#ifndef PolycubeVTKConversion_h
#define PolycubeVTKConversion_h

#include "Candidates/CandidatePairs.h"
#include "Candidates/DummyEdges.h"
#include "Polycube/GridMapping.h"
#include "Polycube/Polycube.h"
#include "Mesh/SurfaceMesh.h"

#include <initializer_list>
#include <string>
#include <vector>

class vtkFieldData;
class vtkPolyData;

namespace PolycubeVTK
{
// Polygons and triangle strips of `input` (vertices and lines are ignored; `ignoredCells` counts them).
// Throws polycube::InputError for an input without polygons.
polycube::SurfaceMesh ToSurfaceMesh(vtkPolyData* input, int* ignoredCells);

// Points and polygons of a surface, into `output` (replacing its geometry).
void FromSurfaceMesh(const polycube::SurfaceMesh& mesh, vtkPolyData* output);

// The polycube structure: corners as points, edges as lines, face loops as polygons, with the arrays of
// PolycubeArrayNames.h. `inputGrid`, when given, are the input polycube's grid coordinates (else = current).
// `pairs` and `dummies`, when given, are appended (ElementType 3 and 4, dummy vertices as points with
// PointKind 1). Positions are the structure's grid coordinates; points are written in world coordinates.
void WriteStructure(const polycube::Polycube& polycube, const polycube::GridMapping& grid,
  const std::vector<polycube::Vec3>* inputGrid, const std::vector<std::string>& warnings, vtkPolyData* output,
  const std::vector<polycube::CandidatePair>* pairs = nullptr,
  const std::vector<polycube::DummyVertex>* dummies = nullptr);

// The pairs and dummies a structure carries (empty when it has none). Throws on inconsistent arrays.
std::vector<polycube::CandidatePair> ReadPairs(vtkPolyData* input);
std::vector<polycube::DummyVertex> ReadDummies(vtkPolyData* input);
// A one-tuple field array (int or double components), replacing one of the same name.
void AddFieldInts(vtkFieldData* fd, const char* name, std::initializer_list<int> values);
void AddFieldDouble(vtkFieldData* fd, const char* name, double value);

// The Warnings strings of a structure.
std::vector<std::string> ReadWarnings(vtkPolyData* input);

// Reads a polycube structure written by WriteStructure (or a later filter that keeps its arrays). Corner
// positions and face coordinates come back in grid coordinates (GridCoordinates); `inputGrid`, when given,
// receives InputGridCoordinates. Cells of other element types (pairs, dummy edges) are skipped. Throws
// polycube::InputError naming the missing array when `input` is not a polycube structure.
void ReadStructure(vtkPolyData* input, polycube::Polycube& polycube, polycube::GridMapping& grid,
  std::vector<polycube::Vec3>* inputGrid);
}

#endif
