// Conversions between vtkPolyData surfaces and the VTK-free library's SurfaceMesh, and one-tuple field
// arrays. Private to the module (not wrapped); the polycube structure is PolycubeStructure.h.
#ifndef PolycubeVTKConversion_h
#define PolycubeVTKConversion_h

#include "Mesh/SurfaceMesh.h"

#include <array>
#include <initializer_list>
#include <string>
#include <vector>

#include <vtkDoubleArray.h> // complete: the returned arrays convert to vtkAbstractArray*
#include <vtkIntArray.h>
#include <vtkSmartPointer.h>

class vtkFieldData;
class vtkPolyData;
class vtkUnstructuredGrid;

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

// A named array of one tuple per value: three doubles per point, one int or double per value.
vtkSmartPointer<vtkDoubleArray> Vec3Array(const char* name, const std::vector<polycube::Vec3>& values);
vtkSmartPointer<vtkIntArray> IntArray(const char* name, const std::vector<int>& values);
vtkSmartPointer<vtkDoubleArray> DoubleArray(const char* name, const std::vector<double>& values);

// Hexahedra (VTK_HEXAHEDRON point order) as the grid's cells, in 32-bit id storage when the ids fit (half
// the memory of VTK's default 64-bit ids: millions of hexahedra).
void SetHexahedra(vtkUnstructuredGrid* grid, const std::vector<std::array<int, 8>>& hexahedra);

}

#endif
