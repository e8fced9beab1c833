#include "vtkPolycubeDistance.h"

#include "Mesh/HausdorffDistance.h"
#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "PolycubeVTKConversion.h"

#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPolycubeDistance);

vtkPolycubeDistance::vtkPolycubeDistance()
  : RelativeErrorBound(polycube::kDefaultRelativeErrorBound)
{
  this->SetNumberOfInputPorts(2);
}

polycubeDefineRangeMacro(vtkPolycubeDistance, RelativeErrorBound, polycube::kRelativeErrorBoundRange);

void vtkPolycubeDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RelativeErrorBound: " << this->RelativeErrorBound << "\n";
}

std::string vtkPolycubeDistance::FailurePrefix(bool) const
{
  return "distance failed";
}

namespace
{
polycube::SurfaceMesh Triangles(vtkPolyData* input)
{
  polycube::SurfaceMesh mesh = PolycubeVTK::ToSurfaceMesh(input, nullptr);
  polycube::SurfaceMesh triangles;
  triangles.points = mesh.points;
  for (const auto& poly : mesh.polygons)
    for (size_t t = 1; t + 1 < poly.size(); ++t)
      triangles.polygons.push_back({ poly[0], poly[t], poly[t + 1] });
  return triangles;
}
}

void vtkPolycubeDistance::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* first = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* second = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  polycube::CheckParameter("RelativeErrorBound", this->RelativeErrorBound, polycube::kRelativeErrorBoundRange);
  const polycube::SurfaceMesh a = Triangles(first), b = Triangles(second);
  const double diagonal = polycube::ComputeBounds(a.points).Diagonal();
  const polycube::HausdorffResult h = polycube::SymmetricHausdorffDistance(a, b, this->RelativeErrorBound * diagonal);
  output->ShallowCopy(first);
  namespace A = PolycubeArrays;
  PolycubeVTK::AddFieldDouble(output->GetFieldData(), A::HausdorffDistance, h.estimate);
  PolycubeVTK::AddFieldDouble(output->GetFieldData(), A::HausdorffDistanceBound, h.UpperBound());
  PolycubeVTK::AddFieldDouble(output->GetFieldData(), A::HausdorffDistancePercent, 100.0 * h.estimate / diagonal);
}
