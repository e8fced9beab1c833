#include "vtkVoronoiAdjacency.h"

#include "Candidates/CandidatePairs.h"
#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "PolycubeStructure.h"
#include "PolycubeVTKConversion.h"

#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkVoronoiAdjacency);

// The wrapper's enumerations are the library's, value for value.
static_assert(vtkVoronoiAdjacency::Voronoi == static_cast<int>(polycube::CandidateMode::Voronoi), "vtkVoronoiAdjacency::Voronoi is the library's value");
static_assert(vtkVoronoiAdjacency::PlaneOrder == static_cast<int>(polycube::CandidateMode::PlaneOrder), "vtkVoronoiAdjacency::PlaneOrder is the library's value");

vtkVoronoiAdjacency::vtkVoronoiAdjacency()
  : CandidateMode(static_cast<int>(polycube::kDefaultCandidateMode))
  , BoxPadding(polycube::kDefaultBoxPadding)
{
  this->SetNumberOfOutputPorts(2);
}

polycubeDefineRangeMacro(vtkVoronoiAdjacency, BoxPadding, polycube::kBoxPaddingRange);

namespace
{
const std::vector<const char*> kCandidateModeNames{ "Voronoi", "PlaneOrder" }; // in value order
} // namespace

void vtkVoronoiAdjacency::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CandidateMode: " << ChoiceName(this->CandidateMode, kCandidateModeNames) << "\n";
  os << indent << "BoxPadding: " << this->BoxPadding << "\n";
}

std::string vtkVoronoiAdjacency::FailurePrefix(bool) const
{
  return "Voronoi adjacency failed";
}

void vtkVoronoiAdjacency::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* voronoi = vtkPolyData::GetData(outputVector, 1);
  CheckChoice("CandidateMode", this->CandidateMode, kCandidateModeNames);
  namespace A = PolycubeArrays;
  PolycubeStructure structure;
  structure.Read(input);
  this->UpdateProgress(0.1);
  const polycube::VoronoiResult v = polycube::ComputeVoronoiPairs(structure.cube, this->BoxPadding);
  this->UpdateProgress(0.8);
  structure.pairs = this->CandidateMode == PlaneOrder ? polycube::ComputePlaneOrderPairs(structure.cube) : v.pairs;
  structure.Write(output);
  const polycube::GridMapping& grid = structure.grid;
  int attract[3] = { 0, 0, 0 }, aligned = 0;
  for (const auto& p : structure.pairs)
  {
    if (p.state == polycube::PairState::Attract)
      ++attract[p.axis];
    if ((p.state == polycube::PairState::Attract || p.state == polycube::PairState::Aligned) && p.alignedAxes)
      ++aligned;
  }
  vtkFieldData* fd = output->GetFieldData();
  PolycubeVTK::AddFieldInts(fd, A::NumberOfPairs, { static_cast<int>(structure.pairs.size()) });
  PolycubeVTK::AddFieldInts(fd, A::CandidateMode, { this->CandidateMode });
  PolycubeVTK::AddFieldInts(fd, A::AttractPairs, { attract[0], attract[1], attract[2] });
  PolycubeVTK::AddFieldInts(fd, A::AlignedPairs, { aligned });
  PolycubeVTK::AddFieldInts(fd, A::ZeroAreaDuals, { v.zeroAreaDuals });
  if (!structure.dummies.empty())
    PolycubeVTK::AddFieldInts(fd, A::NumberOfDummies, { static_cast<int>(structure.dummies.size()) });

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (const auto& e : v.voronoiEdges)
  {
    const vtkIdType a = points->InsertNextPoint(grid.ToWorld(e.first).data());
    const vtkIdType b = points->InsertNextPoint(grid.ToWorld(e.second).data());
    const vtkIdType ends[2] = { a, b };
    lines->InsertNextCell(2, ends);
  }
  voronoi->SetPoints(points);
  voronoi->SetLines(lines);
}
