#include "vtkQuadGrid.h"

#include "Common/Error.h"
#include "PolycubeArrayNames.h"
#include "PolycubeStructure.h"
#include "PolycubeVTKConversion.h"
#include "Layout/QuadLayout.h"
#include "Layout/QuadMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkQuadGrid);

vtkQuadGrid::vtkQuadGrid()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkQuadGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridMode: " << (this->GridMode == UnitGrid ? "UnitGrid" : "CornerPlanes") << "\n";
}

std::string vtkQuadGrid::FailurePrefix(bool) const
{
  return "quad grid failed";
}

void vtkQuadGrid::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* quads = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* separatrices = vtkPolyData::GetData(outputVector, 1);
  namespace A = PolycubeArrays;
  PolycubeStructure structure;
  structure.Read(input);
  const polycube::Polycube& pc = structure.cube;
  const polycube::GridMapping& grid = structure.grid;
  const polycube::QuadMesh mesh = polycube::BuildQuadMesh(pc, static_cast<polycube::GridMode>(this->GridMode));
  this->UpdateProgress(0.5);
  const polycube::QuadLayout layout = polycube::ComputeQuadLayout(mesh);
  this->UpdateProgress(0.9);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), grid.ToWorld(mesh.points[i]).data());
  vtkNew<vtkCellArray> cells;
  for (const auto& q : mesh.quads)
  {
    const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
    cells->InsertNextCell(4, ids);
  }
  quads->SetPoints(points);
  quads->SetPolys(cells);
  const vtkIdType nQuads = static_cast<vtkIdType>(mesh.quads.size());
  vtkNew<vtkIntArray> patchId, patchColor, faceId;
  patchId->SetName(A::PatchId);
  patchColor->SetName(A::PatchColor);
  faceId->SetName(A::FaceId);
  for (auto* a : { patchId.Get(), patchColor.Get(), faceId.Get() })
    a->SetNumberOfTuples(nQuads);
  for (vtkIdType q = 0; q < nQuads; ++q)
  {
    patchId->SetValue(q, layout.patchOfQuad[q]);
    patchColor->SetValue(q, layout.patchColor[layout.patchOfQuad[q]]);
    faceId->SetValue(q, mesh.quadFace[q]);
  }
  quads->GetCellData()->AddArray(patchId);
  quads->GetCellData()->AddArray(patchColor);
  quads->GetCellData()->AddArray(faceId);
  // What to colour by (the macro uses it): a greedy patch colouring, neighbouring patches differ.
  quads->GetCellData()->SetActiveScalars(A::PatchColor);
  const vtkIdType nPoints = static_cast<vtkIdType>(mesh.points.size());
  vtkNew<vtkIntArray> valence, singular;
  valence->SetName(A::Valence);
  singular->SetName(A::Singular);
  valence->SetNumberOfTuples(nPoints);
  singular->SetNumberOfTuples(nPoints);
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    valence->SetValue(p, layout.valence[p]);
    singular->SetValue(p, layout.valence[p] != 4 ? 1 : 0);
  }
  quads->GetPointData()->AddArray(valence);
  quads->GetPointData()->AddArray(singular);
  vtkFieldData* fd = quads->GetFieldData();
  fd->PassData(input->GetFieldData());
  PolycubeVTK::AddFieldInts(fd, A::NumberOfPatches, { layout.numberOfPatches });
  PolycubeVTK::AddFieldInts(fd, A::NumberOfSingularVertices, { layout.numberOfSingular });
  PolycubeVTK::AddFieldInts(fd, A::NumberOfQuads, { static_cast<int>(nQuads) });
  PolycubeVTK::AddFieldInts(fd, A::NonRectangularPatches, { layout.nonRectangularPatches });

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
  separatrices->GetFieldData()->PassData(fd);
  if (layout.nonRectangularPatches > 0)
    vtkWarningMacro(<< layout.nonRectangularPatches << " of " << layout.numberOfPatches
                    << " patches are not topological rectangles");
}
