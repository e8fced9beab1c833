// Conversions between vtkPolyData and the VTK-free core types. Private to the module (not wrapped).
#ifndef PolycubeVTKConversion_h
#define PolycubeVTKConversion_h

#include "GridMapping.h"
#include "Polycube.h"
#include "SurfaceMesh.h"

#include <string>
#include <vector>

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
void WriteStructure(const polycube::Polycube& polycube, const polycube::GridMapping& grid,
  const std::vector<polycube::Vec3>* inputGrid, const std::vector<std::string>& warnings, vtkPolyData* output);

// Reads a polycube structure written by WriteStructure (or a later filter that keeps its arrays). Corner
// positions and face coordinates come back in grid coordinates (GridCoordinates); `inputGrid`, when given,
// receives InputGridCoordinates. Cells of other element types (pairs, dummy edges) are skipped. Throws
// polycube::InputError naming the missing array when `input` is not a polycube structure.
void ReadStructure(vtkPolyData* input, polycube::Polycube& polycube, polycube::GridMapping& grid,
  std::vector<polycube::Vec3>* inputGrid);
}

#endif
