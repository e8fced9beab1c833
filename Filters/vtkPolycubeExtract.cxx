#include "vtkPolycubeExtract.h"

#include "Common/Error.h"
#include "Common/GraphColoring.h"
#include "Polycube/GridMapping.h"
#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "PolycubeStructure.h"
#include "Polycube/PolycubeExtraction.h"
#include "PolycubeVTKConversion.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPolycubeExtract);

vtkPolycubeExtract::vtkPolycubeExtract()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  const polycube::ExtractionOptions defaults;
  this->AngleTolerance = defaults.angleToleranceDegrees;
  this->MergeTolerance = defaults.mergeTolerance;
  this->PlanarityTolerance = defaults.planarityTolerance;
  const polycube::GridOptions grid;
  this->GridSpacing = grid.spacing;
  this->GridResolution = grid.resolution;
}

polycubeDefineRangeMacro(vtkPolycubeExtract, AngleTolerance, polycube::ExtractionRange::angleToleranceDegrees);
polycubeDefineRangeMacro(vtkPolycubeExtract, MergeTolerance, polycube::ExtractionRange::mergeTolerance);
polycubeDefineRangeMacro(vtkPolycubeExtract, PlanarityTolerance, polycube::ExtractionRange::planarityTolerance);
polycubeDefineRangeMacro(vtkPolycubeExtract, GridSpacing, polycube::GridRange::spacing);
polycubeDefineRangeMacro(vtkPolycubeExtract, GridResolution, polycube::GridRange::resolution);

bool vtkPolycubeExtract::IsAxisAligned(vtkPolyData* surface, double angleToleranceDegrees)
{
  return surface && polycube::IsAxisAligned(PolycubeVTK::ToSurfaceMesh(surface, nullptr), angleToleranceDegrees);
}

void vtkPolycubeExtract::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AngleTolerance: " << this->AngleTolerance << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "PlanarityTolerance: " << this->PlanarityTolerance << "\n";
  os << indent << "GridSpacing: " << this->GridSpacing << "\n";
  os << indent << "GridResolution: " << this->GridResolution << "\n";
  os << indent << "HoldPlanesApart: " << this->HoldPlanesApart << "\n";
}

std::string vtkPolycubeExtract::FailurePrefix(bool badInput) const
{
  return badInput ? "not a valid polycube" : "extraction failed";
}

void vtkPolycubeExtract::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* structure = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  namespace A = PolycubeArrays;
  int ignored = 0;
  const polycube::SurfaceMesh mesh = PolycubeVTK::ToSurfaceMesh(input, &ignored);
  this->UpdateProgress(0.1);
  polycube::ExtractionOptions options;
  options.angleToleranceDegrees = this->AngleTolerance;
  options.mergeTolerance = this->MergeTolerance;
  options.planarityTolerance = this->PlanarityTolerance;
  polycube::ExtractionResult result = polycube::ExtractPolycube(mesh, options);
  this->UpdateProgress(0.8);
  const polycube::Bounds bounds = polycube::ComputeBounds(result.surface.points);
  const double gap = polycube::SmallestPlaneGap(result.polycube); // world units
  int resolution = this->GridResolution;
  if (this->HoldPlanesApart && this->GridSpacing == 0.0)
  {
    polycube::CheckParameter("GridResolution", resolution, polycube::GridRange::resolution);
    const int holding = polycube::ResolutionHoldingPlanes(bounds, gap);
    if (holding > resolution)
    {
      result.warnings.push_back(polycube::Message("GridResolution ", resolution, " puts the closest two planes ",
        gap / (bounds.LongestSide() / resolution), " cells apart: raised to ", holding,
        ", the smallest that keeps every two planes a cell apart (HoldPlanesApart)"));
      resolution = holding;
    }
  }
  const polycube::GridMapping grid = polycube::MakeGridMapping(bounds, this->GridSpacing, resolution);
  if (ignored > 0)
    result.warnings.push_back(polycube::Message(ignored, " vertex and line cells of the input were ignored"));

  // The structure is stored on the grid (the positions every later filter optimises).
  const polycube::Polycube onGrid = polycube::PolycubeInGridCoordinates(result.polycube, grid);
  PolycubeStructure written;
  written.cube = onGrid;
  written.grid = grid;
  written.warnings = result.warnings;
  written.Write(structure);
  vtkNew<vtkDoubleArray> snap;
  snap->SetName(A::MaxSnapDistance);
  snap->InsertNextValue(result.maxSnapDistance);
  structure->GetFieldData()->AddArray(snap);
  PolycubeVTK::AddFieldDouble(structure->GetFieldData(), A::SmallestPlaneGap, gap / grid.spacing);
  PolycubeVTK::AddFieldInts(structure->GetFieldData(), A::GridResolutionUsed,
    { this->GridSpacing == 0.0 ? resolution : 0 });

  PolycubeVTK::FromSurfaceMesh(result.surface, surface);
  const vtkIdType nCells = static_cast<vtkIdType>(result.surface.polygons.size());
  std::vector<std::vector<int>> faceNeighbors(result.polycube.faces.size());
  for (const auto& edge : result.polycube.edges)
  {
    faceNeighbors[edge.faces[0]].push_back(edge.faces[1]);
    faceNeighbors[edge.faces[1]].push_back(edge.faces[0]);
  }
  const std::vector<int> faceColor = polycube::GreedyColoring(faceNeighbors);
  vtkNew<vtkIntArray> faceId, faceLabel, faceColors, inputCell;
  faceId->SetName(A::FaceId);
  faceLabel->SetName(A::FaceLabel);
  faceColors->SetName(A::FaceColor);
  inputCell->SetName(A::InputCellId);
  for (auto* a : { faceId.Get(), faceLabel.Get(), faceColors.Get(), inputCell.Get() })
    a->SetNumberOfTuples(nCells);
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    const int f = result.cellFace[c];
    faceId->SetValue(c, f);
    faceLabel->SetValue(c, result.polycube.faces[f].label);
    faceColors->SetValue(c, faceColor[f]);
    inputCell->SetValue(c, result.clean.sourceCell[c]);
  }
  for (auto* a : { faceId.Get(), faceLabel.Get(), faceColors.Get(), inputCell.Get() })
    surface->GetCellData()->AddArray(a);
  surface->GetCellData()->SetActiveScalars(A::FaceColor); // neighbouring faces differ
  const vtkIdType nPoints = static_cast<vtkIdType>(result.surface.points.size());
  vtkNew<vtkIntArray> cornerId, inputPoint;
  cornerId->SetName(A::CornerId);
  inputPoint->SetName(A::InputPointId);
  cornerId->SetNumberOfTuples(nPoints);
  inputPoint->SetNumberOfTuples(nPoints);
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    cornerId->SetValue(p, result.pointCorner[p]);
    inputPoint->SetValue(p, result.clean.sourcePoint[p]);
  }
  surface->GetPointData()->AddArray(cornerId);
  surface->GetPointData()->AddArray(inputPoint);
  surface->GetFieldData()->PassData(structure->GetFieldData());
  // What a model with the same connectivity must have (vtkLayoutTransfer checks it).
  PolycubeVTK::AddFieldInts(surface->GetFieldData(), A::InputNumberOfPoints, { static_cast<int>(mesh.points.size()) });
  PolycubeVTK::AddFieldInts(surface->GetFieldData(), A::InputNumberOfCells, { static_cast<int>(mesh.polygons.size()) });
  for (const auto& w : result.warnings)
    vtkWarningMacro(<< w);
}
