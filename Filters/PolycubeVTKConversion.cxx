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
#include <vtkUnsignedCharArray.h>

#include <algorithm>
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
}
