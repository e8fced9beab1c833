#include "vtkDummyEdges.h"

#include "Candidates/DummyEdges.h"
#include "Candidates/PlaneGuards.h"
#include "PolycubeArrayNames.h"
#include "PolycubeStructure.h"
#include "PolycubeVTKConversion.h"

#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkDummyEdges);

void vtkDummyEdges::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

std::string vtkDummyEdges::FailurePrefix(bool) const
{
  return "dummy edges failed";
}

void vtkDummyEdges::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  PolycubeStructure structure;
  structure.Read(input);
  this->UpdateProgress(0.2);
  structure.dummies = polycube::ComputeDummies(structure.cube);
  this->UpdateProgress(0.6);
  structure.guards = polycube::ComputePlaneGuards(structure.cube);
  this->UpdateProgress(0.8);
  structure.Write(output);
  // Keep the pair statistics of an upstream VoronoiAdjacency.
  vtkFieldData* in = input->GetFieldData();
  for (const char* name : { PolycubeArrays::NumberOfPairs, PolycubeArrays::AttractPairs,
         PolycubeArrays::AlignedPairs, PolycubeArrays::ZeroAreaDuals, PolycubeArrays::CandidateMode })
    if (vtkAbstractArray* a = in->GetAbstractArray(name))
      output->GetFieldData()->AddArray(a);
  PolycubeVTK::AddFieldInts(
    output->GetFieldData(), PolycubeArrays::NumberOfDummies, { static_cast<int>(structure.dummies.size()) });
  PolycubeVTK::AddFieldInts(
    output->GetFieldData(), PolycubeArrays::NumberOfGuards, { static_cast<int>(structure.guards.size()) });
}
