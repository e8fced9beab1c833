#include "vtkLayoutTransfer.h"

#include "Common/Error.h"
#include "Layout/LayoutTransfer.h"
#include "Layout/QuadLayout.h"
#include "PolycubeArrayNames.h"
#include "PolycubeModelInputs.h"
#include "PolycubeVTKConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkLayoutTransfer);

vtkLayoutTransfer::vtkLayoutTransfer()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

void vtkLayoutTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

std::string vtkLayoutTransfer::FailurePrefix(bool badInput) const
{
  return badInput ? "cannot carry the layout to the model" : "layout transfer failed";
}

namespace
{
namespace A = PolycubeArrays;
using PolycubeVTK::IntValues;
using PolycubeVTK::RequiredArray;
}

void vtkLayoutTransfer::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* quads = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* modelData = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* surfaceData = vtkPolyData::GetData(inputVector[2], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* separatrices = vtkPolyData::GetData(outputVector, 1);
  if (!quads || !modelData || !surfaceData)
    throw polycube::InputError("three inputs are needed: the quad mesh (QuadGrid), the model, and the input polycube "
                               "surface (PolycubeExtract's second output)");
  const char* quadWhat = "the quad mesh (input 0, QuadGrid's first output)";
  vtkDataArray* onInput = RequiredArray(quads, quads->GetPointData(), A::InputPolycubePoint, quadWhat);
  const std::vector<int> quadFace = IntValues(RequiredArray(quads, quads->GetCellData(), A::FaceId, quadWhat));
  PolycubeModelInputs inputs;
  inputs.Read(modelData, surfaceData);
  this->ReportProgress(0.2, "the model has the polycube's connectivity");

  // Each quad-mesh point on the input polycube, with the face of its first quad.
  const polycube::SurfaceMesh mesh = PolycubeVTK::ToSurfaceMesh(quads, nullptr);
  if (quadFace.size() != mesh.polygons.size())
    throw polycube::InputError(polycube::Message(quadWhat, " has ", quadFace.size(), " FaceId values for ",
      mesh.polygons.size(), " quads"));
  std::vector<int> pointFace(mesh.points.size(), -1);
  for (size_t q = 0; q < mesh.polygons.size(); ++q)
    for (int p : mesh.polygons[q])
      if (pointFace[static_cast<size_t>(p)] < 0)
        pointFace[static_cast<size_t>(p)] = quadFace[q];
  std::vector<polycube::Vec3> start(mesh.points.size());
  for (size_t p = 0; p < mesh.points.size(); ++p)
    onInput->GetTuple(static_cast<vtkIdType>(p), start[p].data());
  const polycube::ModelPlacement placed = inputs.Place(start, pointFace, quadWhat);
  this->ReportProgress(0.7, "points placed on the model");

  output->ShallowCopy(quads);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(placed.points.size()));
  for (size_t p = 0; p < placed.points.size(); ++p)
    points->SetPoint(static_cast<vtkIdType>(p), placed.points[p].data());
  output->SetPoints(points);

  // The layout recounted on the mapped mesh (its connectivity is the quad mesh's): the same patches and
  // singular vertices, and the separatrices as point chains.
  polycube::QuadMesh quadMesh;
  quadMesh.points = placed.points;
  for (const auto& q : mesh.polygons)
  {
    if (q.size() != 4)
      throw polycube::InputError(polycube::Message(quadWhat, " has a cell of ", q.size(), " points"));
    quadMesh.quads.push_back({ q[0], q[1], q[2], q[3] });
  }
  quadMesh.quadFace = quadFace;
  const polycube::QuadLayout layout = polycube::ComputeQuadLayout(quadMesh);
  vtkFieldData* fd = output->GetFieldData();
  vtkDataArray* expected = fd->GetArray(A::NumberOfPatches);
  if (expected && static_cast<int>(expected->GetComponent(0, 0)) != layout.numberOfPatches)
    throw std::logic_error(polycube::Message("the layout on the model has ", layout.numberOfPatches,
      " patches, the quad mesh ", expected->GetComponent(0, 0), ": please report this input"));
  vtkNew<vtkFieldData> fields;
  fields->DeepCopy(quads->GetFieldData());
  output->SetFieldData(fields);
  PolycubeVTK::AddFieldInts(fields, A::NumberOfPatches, { layout.numberOfPatches });
  PolycubeVTK::AddFieldInts(fields, A::NumberOfSingularVertices, { layout.numberOfSingular });
  PolycubeVTK::AddFieldInts(fields, A::NumberOfSeparatrices, { static_cast<int>(layout.separatrices.size()) });
  PolycubeVTK::AddFieldInts(fields, A::ModelUnlocatedPoints, { placed.unlocated });
  PolycubeVTK::AddFieldDouble(fields, A::ModelLocationDistance, placed.largestDistance);

  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> separatrixId;
  separatrixId->SetName(A::SeparatrixId);
  for (size_t s = 0; s < layout.separatrices.size(); ++s)
  {
    const auto& chain = layout.separatrices[s];
    lines->InsertNextCell(static_cast<vtkIdType>(chain.size()));
    for (int p : chain)
      lines->InsertCellPoint(p);
    separatrixId->InsertNextValue(static_cast<int>(s));
  }
  separatrices->SetPoints(points);
  separatrices->SetLines(lines);
  separatrices->GetCellData()->AddArray(separatrixId);
  separatrices->GetFieldData()->ShallowCopy(fields);
  if (placed.unlocated > 0)
    vtkWarningMacro(<< placed.unlocated << " quad-mesh points fell in no triangle of their face on the polycube "
                    << "surface (at most " << placed.largestDistance << " away); the nearest triangle was used");
}
