#include "PolycubeVTKConversion.h"

#include "Common/Error.h"
#include "PolycubeArrayNames.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkCellType.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <cmath>

namespace PolycubeVTK
{
polycube::SurfaceMesh ToSurfaceMesh(vtkPolyData* input, int* ignoredCells)
{
  polycube::SurfaceMesh mesh;
  if (!input)
    throw polycube::InputError("no input surface");
  if (ignoredCells)
    *ignoredCells = static_cast<int>(input->GetNumberOfVerts() + input->GetNumberOfLines());
  const vtkIdType nPoints = input->GetNumberOfPoints();
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    throw polycube::InputError(polycube::Message("the input has no polygons (", nPoints, " points, ",
      input->GetNumberOfCells(), " cells of other kinds)"));
  }
  mesh.points.resize(nPoints);
  for (vtkIdType i = 0; i < nPoints; ++i)
    input->GetPoint(i, mesh.points[i].data());
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    std::vector<int> poly(ids->GetNumberOfIds());
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      poly[k] = static_cast<int>(ids->GetId(k));
    mesh.polygons.push_back(std::move(poly));
  }
  vtkCellArray* strips = input->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(ids);)
  {
    // Strip triangle t is (t, t+1, t+2), every other one reversed to keep the orientation.
    for (vtkIdType t = 0; t + 2 < ids->GetNumberOfIds(); ++t)
    {
      const int a = static_cast<int>(ids->GetId(t)), b = static_cast<int>(ids->GetId(t + 1)),
                c = static_cast<int>(ids->GetId(t + 2));
      mesh.polygons.push_back(t % 2 == 0 ? std::vector<int>{ a, b, c } : std::vector<int>{ b, a, c });
    }
  }
  return mesh;
}

void FromSurfaceMesh(const polycube::SurfaceMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  vtkNew<vtkCellArray> polys;
  for (const auto& poly : mesh.polygons)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(poly.size()));
    for (int id : poly)
      polys->InsertCellPoint(id);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
}

void AddFieldInts(vtkFieldData* fd, const char* name, std::initializer_list<int> values)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->SetNumberOfTuples(1);
  int k = 0;
  for (int v : values)
    a->SetTypedComponent(0, k++, v);
  fd->AddArray(a);
}

void AddFieldDouble(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

vtkSmartPointer<vtkDoubleArray> Vec3Array(const char* name, const std::vector<polycube::Vec3>& values)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
    a->SetTypedTuple(static_cast<vtkIdType>(i), values[i].data());
  return a;
}

namespace
{
template <class Array, class Value>
vtkSmartPointer<Array> ValueArray(const char* name, const std::vector<Value>& values)
{
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  return a;
}
}

vtkSmartPointer<vtkIntArray> IntArray(const char* name, const std::vector<int>& values)
{
  return ValueArray<vtkIntArray>(name, values);
}

vtkSmartPointer<vtkDoubleArray> DoubleArray(const char* name, const std::vector<double>& values)
{
  return ValueArray<vtkDoubleArray>(name, values);
}

namespace
{
// Hexahedra as one cell type: offsets and connectivity in one go, in 32-bit storage when the ids fit (half
// the memory of VTK's default 64-bit ids: millions of hexahedra).
template <typename IdArray>
void SetHexahedraAs(vtkUnstructuredGrid* grid, const std::vector<std::array<int, 8>>& hexahedra)
{
  const vtkIdType n = static_cast<vtkIdType>(hexahedra.size());
  vtkNew<IdArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(8 * n);
  for (vtkIdType h = 0; h < n; ++h)
  {
    offsets->SetValue(h, static_cast<typename IdArray::ValueType>(8 * h));
    for (int c = 0; c < 8; ++c)
      connectivity->SetValue(8 * h + c, hexahedra[static_cast<size_t>(h)][c]);
  }
  offsets->SetValue(n, static_cast<typename IdArray::ValueType>(8 * n));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(n);
  types->FillValue(VTK_HEXAHEDRON);
  grid->SetCells(types, cells);
}
}

void SetHexahedra(vtkUnstructuredGrid* grid, const std::vector<std::array<int, 8>>& hexahedra)
{
  if (8 * static_cast<int64_t>(hexahedra.size()) < std::numeric_limits<vtkTypeInt32>::max())
    SetHexahedraAs<vtkTypeInt32Array>(grid, hexahedra);
  else
    SetHexahedraAs<vtkTypeInt64Array>(grid, hexahedra);
}

}
