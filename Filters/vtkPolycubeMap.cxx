#include "vtkPolycubeMap.h"

#include "Common/Error.h"
#include "Map/PolycubeMap.h"
#include "Polycube/PolycubeExtraction.h"
#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "PolycubeVTKConversion.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

vtkStandardNewMacro(vtkPolycubeMap);

vtkPolycubeMap::vtkPolycubeMap()
{
  this->SetNumberOfOutputPorts(2);
  const polycube::PolycubeMapOptions defaults;
  this->Fidelity = defaults.labeling.fidelity;
  this->Compactness = defaults.labeling.compactness;
  this->RepairRounds = defaults.repairRounds;
  this->SearchCompactness = defaults.searchCompactness;
  this->AngleTolerance = polycube::ExtractionOptions().angleToleranceDegrees;
}

polycubeDefineRangeMacro(vtkPolycubeMap, Fidelity, polycube::LabelingRange::fidelity);
polycubeDefineRangeMacro(vtkPolycubeMap, Compactness, polycube::LabelingRange::compactness);
polycubeDefineRangeMacro(vtkPolycubeMap, RepairRounds, polycube::PolycubeMapRange::repairRounds);
polycubeDefineRangeMacro(vtkPolycubeMap, AngleTolerance, polycube::ExtractionRange::angleToleranceDegrees);

void vtkPolycubeMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Fidelity: " << this->Fidelity << "\n";
  os << indent << "Compactness: " << this->Compactness << "\n";
  os << indent << "RepairRounds: " << this->RepairRounds << "\n";
  os << indent << "SearchCompactness: " << this->SearchCompactness << "\n";
  os << indent << "PassPolycubes: " << this->PassPolycubes << "\n";
  os << indent << "AngleTolerance: " << this->AngleTolerance << "\n";
}

std::string vtkPolycubeMap::FailurePrefix(bool badInput) const
{
  return badInput ? "no polycube map" : "polycube map failed";
}

void vtkPolycubeMap::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace A = PolycubeArrays;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* polycube = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* model = vtkPolyData::GetData(outputVector, 1);
  int ignored = 0;
  const polycube::SurfaceMesh mesh = PolycubeVTK::ToSurfaceMesh(input, &ignored);
  polycube::CheckParameter("AngleTolerance", this->AngleTolerance, polycube::ExtractionRange::angleToleranceDegrees);
  if (this->PassPolycubes && polycube::IsAxisAligned(mesh, this->AngleTolerance))
  {
    for (vtkPolyData* out : { polycube, model })
    {
      out->ShallowCopy(input);
      PolycubeVTK::AddFieldInts(out->GetFieldData(), A::InputWasPolycube, { 1 });
    }
    return;
  }
  polycube::PolycubeMapOptions options;
  options.labeling.fidelity = this->Fidelity;
  options.labeling.compactness = this->Compactness;
  options.repairRounds = this->RepairRounds;
  options.searchCompactness = this->SearchCompactness;
  const polycube::PolycubeMapResult map = polycube::MapToPolycube(mesh, options,
    [this](double fraction, const std::string& text) { this->ReportProgress(fraction, text); });
  PolycubeVTK::FromSurfaceMesh(map.polycube, polycube);
  PolycubeVTK::FromSurfaceMesh(map.model, model);
  for (vtkPolyData* out : { polycube, model })
  {
    vtkNew<vtkIntArray> label, chart;
    label->SetName(A::ChartLabel);
    chart->SetName(A::ChartId);
    for (size_t t = 0; t < map.label.size(); ++t)
    {
      label->InsertNextValue(map.label[t]);
      chart->InsertNextValue(map.chart[t]);
    }
    out->GetCellData()->AddArray(label);
    out->GetCellData()->AddArray(chart);
    out->GetCellData()->SetActiveScalars(A::ChartId);
    vtkFieldData* fd = out->GetFieldData();
    PolycubeVTK::AddFieldInts(fd, A::NumberOfCharts, { map.charts });
    PolycubeVTK::AddFieldInts(fd, A::NumberOfCorners, { map.corners });
    PolycubeVTK::AddFieldInts(fd, A::NumberOfRepairs, { static_cast<int>(map.repairs.size()) });
    PolycubeVTK::AddFieldInts(fd, A::FlippedTriangles, { map.flipped });
    PolycubeVTK::AddFieldInts(fd, A::InputWasPolycube, { 0 });
    PolycubeVTK::AddFieldInts(fd, A::SplitEdges, { map.splitEdges });
    PolycubeVTK::AddFieldInts(fd, A::MapGuided, { map.guided ? 1 : 0 });
    PolycubeVTK::AddFieldInts(fd, A::LabelFlowIterations, { map.flowIterations });
    PolycubeVTK::AddFieldDouble(fd, A::MapCompactness, map.compactness);
    PolycubeVTK::AddFieldDouble(fd, A::AreaDistortionMean, map.distortion.areaMean);
    PolycubeVTK::AddFieldDouble(fd, A::AreaDistortionMax, map.distortion.areaMax);
    PolycubeVTK::AddFieldDouble(fd, A::AngleDistortionMean, map.distortion.angleMean);
    PolycubeVTK::AddFieldDouble(fd, A::AngleDistortionMax, map.distortion.angleMax);
    vtkNew<vtkStringArray> repairs;
    repairs->SetName(A::MapRepairs);
    for (const auto& r : map.repairs)
      repairs->InsertNextValue(r);
    fd->AddArray(repairs);
  }
  if (ignored > 0)
    vtkWarningMacro(<< ignored << " vertex and line cells of the input were ignored");
}
