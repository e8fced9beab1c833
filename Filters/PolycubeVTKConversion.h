// Conversions between vtkPolyData surfaces and the VTK-free library's SurfaceMesh, and one-tuple field
// arrays. Private to the module (not wrapped); the polycube structure is PolycubeStructure.h.
#ifndef PolycubeVTKConversion_h
#define PolycubeVTKConversion_h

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

// A one-tuple field array (int or double components), replacing one of the same name.
void AddFieldInts(vtkFieldData* fd, const char* name, std::initializer_list<int> values);
void AddFieldDouble(vtkFieldData* fd, const char* name, double value);

}

#endif
