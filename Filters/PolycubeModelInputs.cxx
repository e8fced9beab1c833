#include "PolycubeModelInputs.h"

#include "Common/Error.h"
#include "PolycubeArrayNames.h"
#include "PolycubeVTKConversion.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <string>

namespace PolycubeVTK
{
vtkDataArray* RequiredArray(vtkPolyData* data, vtkFieldData* arrays, const char* name, const char* what)
{
  vtkDataArray* a = arrays->GetArray(name);
  if (!a || (data && a->GetNumberOfTuples() == 0))
    throw polycube::InputError(polycube::Message(what, " has no ", name, " array"));
  return a;
}

std::vector<int> IntValues(vtkDataArray* a)
{
  std::vector<int> values(static_cast<size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    values[static_cast<size_t>(i)] = static_cast<int>(a->GetComponent(i, 0));
  return values;
}
}

namespace
{
namespace A = PolycubeArrays;
using PolycubeVTK::IntValues;
using PolycubeVTK::RequiredArray;

std::string Points(const std::vector<int>& ids)
{
  std::string text = "(";
  for (size_t i = 0; i < ids.size(); ++i)
    text += (i ? ", " : "") + std::to_string(ids[i]);
  return text + ")";
}

// The model must be the polycube with other positions: its points and cells, each cell with the same points.
void CheckSameConnectivity(const polycube::SurfaceMesh& model, const polycube::SurfaceMesh& dense,
  const std::vector<int>& denseCellOfInput, const std::vector<int>& densePointOfInput, int polycubePoints,
  int polycubeCells)
{
  if (static_cast<int>(model.points.size()) != polycubePoints || static_cast<int>(model.polygons.size()) != polycubeCells)
    throw polycube::InputError(polycube::Message("the model has ", model.points.size(), " points and ",
      model.polygons.size(), " cells, the polycube ", polycubePoints, " and ", polycubeCells,
      ": a polycube map keeps the model's vertices and cells (vertex i of the polycube is vertex i of the model); "
      "is this the model the polycube was made from?"));
  for (size_t c = 0; c < dense.polygons.size(); ++c)
  {
    const int cell = denseCellOfInput[c];
    std::vector<int> polycube, mine;
    for (int p : dense.polygons[c])
      polycube.push_back(densePointOfInput[static_cast<size_t>(p)]);
    if (cell < 0 || cell >= polycubeCells)
      throw polycube::InputError(polycube::Message("polycube surface cell ", c, " names input cell ", cell));
    mine = model.polygons[static_cast<size_t>(cell)];
    std::vector<int> a = polycube, b = mine;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b)
      throw polycube::InputError(polycube::Message("cell ", cell, " differs: the polycube's has points ",
        Points(polycube), ", the model's ", Points(mine), " (the model must have the polycube's connectivity)"));
  }
}
}

void PolycubeModelInputs::Read(vtkPolyData* modelData, vtkPolyData* surfaceData)
{
  const char* surfaceWhat = "the polycube surface (input 2, PolycubeExtract's second output)";
  this->densePointOfInput =
    IntValues(RequiredArray(surfaceData, surfaceData->GetPointData(), A::InputPointId, surfaceWhat));
  const std::vector<int> denseCellOfInput =
    IntValues(RequiredArray(surfaceData, surfaceData->GetCellData(), A::InputCellId, surfaceWhat));
  this->denseCellFace = IntValues(RequiredArray(surfaceData, surfaceData->GetCellData(), A::FaceId, surfaceWhat));
  const std::vector<int> faceLabels =
    IntValues(RequiredArray(nullptr, surfaceData->GetFieldData(), A::FaceLabels, surfaceWhat));
  const int polycubePoints = static_cast<int>(
    RequiredArray(nullptr, surfaceData->GetFieldData(), A::InputNumberOfPoints, surfaceWhat)->GetComponent(0, 0));
  const int polycubeCells = static_cast<int>(
    RequiredArray(nullptr, surfaceData->GetFieldData(), A::InputNumberOfCells, surfaceWhat)->GetComponent(0, 0));
  this->model = PolycubeVTK::ToSurfaceMesh(modelData, nullptr);
  this->dense = PolycubeVTK::ToSurfaceMesh(surfaceData, nullptr);
  CheckSameConnectivity(this->model, this->dense, denseCellOfInput, this->densePointOfInput, polycubePoints,
    polycubeCells);
  this->faceAxis.clear();
  for (int label : faceLabels)
    this->faceAxis.push_back(polycube::LabelAxis(label));
}

polycube::ModelPlacement PolycubeModelInputs::Place(const std::vector<polycube::Vec3>& onInput,
  const std::vector<int>& pointFace, const char* what) const
{
  for (int f : pointFace)
    if (f < 0 || f >= static_cast<int>(this->faceAxis.size()))
      throw polycube::InputError(polycube::Message(what, " names face ", f, "; the polycube surface has ",
        this->faceAxis.size(), " faces (a mesh of another polycube?)"));
  return polycube::PlaceOnModel(onInput, pointFace, this->dense, this->denseCellFace, this->faceAxis,
    this->densePointOfInput, this->model.points);
}
