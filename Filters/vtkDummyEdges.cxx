#include "vtkDummyEdges.h"

#include "Candidates/DummyEdges.h"
#include "PolycubeArrayNames.h"
#include "PolycubeVTKConversion.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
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

int vtkDummyEdges::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkDummyEdges::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  try
  {
    polycube::Polycube pc;
    polycube::GridMapping grid;
    std::vector<polycube::Vec3> inputGrid;
    PolycubeVTK::ReadStructure(input, pc, grid, &inputGrid);
    const std::vector<polycube::CandidatePair> pairs = PolycubeVTK::ReadPairs(input);
    this->UpdateProgress(0.2);
    const std::vector<polycube::DummyVertex> dummies = polycube::ComputeDummies(pc);
    this->UpdateProgress(0.8);
    PolycubeVTK::WriteStructure(pc, grid, &inputGrid, PolycubeVTK::ReadWarnings(input), output,
      pairs.empty() ? nullptr : &pairs, &dummies);
    // Keep the pair statistics of an upstream VoronoiAdjacency.
    vtkFieldData* in = input->GetFieldData();
    for (const char* name : { PolycubeArrays::NumberOfPairs, PolycubeArrays::AttractPairs,
           PolycubeArrays::AlignedPairs, PolycubeArrays::ZeroAreaDuals })
      if (vtkAbstractArray* a = in->GetAbstractArray(name))
        output->GetFieldData()->AddArray(a);
    PolycubeVTK::AddFieldInts(output->GetFieldData(), PolycubeArrays::NumberOfDummies, { static_cast<int>(dummies.size()) });
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< "dummy edges failed: " << e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}
