#include "vtkAlignmentSolve.h"

#include "Alignment/AlignmentOptimizer.h"
#include "Common/Error.h"
#include "PolycubeArrayNames.h"
#include "Alignment/PolycubeValidation.h"
#include "PolycubeVTKConversion.h"
#include "Layout/QuadLayout.h"
#include "Layout/QuadMesh.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>

vtkStandardNewMacro(vtkAlignmentSolve);

vtkAlignmentSolve::vtkAlignmentSolve()
{
  this->SetNumberOfOutputPorts(3);
}

void vtkAlignmentSolve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Beta: " << this->Beta << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "RunFinalStep: " << this->RunFinalStep << "\n";
  os << indent << "QuantizationReference: " << this->QuantizationReference << "\n";
  os << indent << "KeepFewerPatches: " << this->KeepFewerPatches << "\n";
  os << indent << "ValidateWithTetGen: " << this->ValidateWithTetGen << "\n";
  os << indent << "SolverNodeLimit: " << this->SolverNodeLimit << "\n";
  os << indent << "SolverTimeLimit: " << this->SolverTimeLimit << "\n";
  os << indent << "ModelFileName: " << this->ModelFileName << "\n";
}

int vtkAlignmentSolve::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
template <typename ArrayT, typename Value>
void AddColumn(vtkFieldData* fd, const char* name, const std::vector<polycube::StepReport>& steps, Value get)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  for (const auto& s : steps)
    a->InsertNextValue(get(s));
  fd->AddArray(a);
}

int Patches(const polycube::Polycube& pc, polycube::GridMode mode)
{
  return polycube::ComputeQuadLayout(polycube::BuildQuadMesh(pc, mode)).numberOfPatches;
}
}

int vtkAlignmentSolve::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* quantized = vtkPolyData::GetData(outputVector, 2);
  output->Initialize();
  surface->Initialize();
  quantized->Initialize();
  namespace A = PolycubeArrays;
  try
  {
    polycube::Polycube pc;
    polycube::GridMapping grid;
    std::vector<polycube::Vec3> inputGrid;
    PolycubeVTK::ReadStructure(input, pc, grid, &inputGrid);
    // The optimisation measures against the input polycube: the structure's input positions.
    for (size_t i = 0; i < pc.corners.size(); ++i)
      pc.corners[i].position = inputGrid[i];
    for (auto& f : pc.faces)
      f.coordinate = pc.corners[f.loops[0][0]].position[polycube::LabelAxis(f.label)];
    const std::vector<polycube::CandidatePair> pairs = PolycubeVTK::ReadPairs(input);
    const std::vector<polycube::DummyVertex> dummies = PolycubeVTK::ReadDummies(input);

    polycube::AlignmentOptions options;
    options.alpha = this->Alpha;
    options.beta = this->Beta;
    options.maxIterations = this->MaxIterations;
    options.iterations = this->Iterations;
    options.finalStep = this->RunFinalStep;
    options.quantizedReference = this->QuantizationReference;
    options.keepFewerPatches = this->KeepFewerPatches;
    options.useTetGen = this->ValidateWithTetGen;
    options.nodeLimit = this->SolverNodeLimit;
    options.timeLimitSeconds = this->SolverTimeLimit;
    options.modelPrefix = this->ModelFileName;
    if (this->SolverTimeLimit < 0 || !std::isfinite(this->SolverTimeLimit))
      throw polycube::InputError("SolverTimeLimit must be >= 0 seconds");
    const polycube::AlignmentResult result = polycube::OptimizeAlignment(pc, pairs.empty() ? nullptr : &pairs,
      dummies.empty() ? nullptr : &dummies, options, [this](double fraction, const std::string& message) {
        this->SetProgressText(message.c_str());
        this->UpdateProgress(fraction);
      });

    std::vector<std::string> warnings = PolycubeVTK::ReadWarnings(input);
    warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
    PolycubeVTK::WriteStructure(result.polycube, grid, &inputGrid, warnings, output);
    polycube::SurfaceMesh dense = polycube::PolycubeSurface(result.polycube);
    for (auto& p : dense.points)
      p = grid.ToWorld(p);
    PolycubeVTK::FromSurfaceMesh(dense, surface);
    if (result.hasQuantized)
      PolycubeVTK::WriteStructure(result.quantized, grid, &inputGrid, {}, quantized);

    vtkFieldData* fd = output->GetFieldData();
    const auto& steps = result.steps;
    AddColumn<vtkStringArray>(fd, A::StepName, steps, [](const polycube::StepReport& s) { return s.step; });
    AddColumn<vtkDoubleArray>(fd, A::StepAlpha, steps, [](const polycube::StepReport& s) { return s.alpha; });
    AddColumn<vtkDoubleArray>(fd, A::StepBeta, steps, [](const polycube::StepReport& s) { return s.beta; });
    AddColumn<vtkIntArray>(fd, A::StepAttempts, steps, [](const polycube::StepReport& s) { return s.attempts; });
    AddColumn<vtkIntArray>(fd, A::StepAlignments, steps, [](const polycube::StepReport& s) { return s.alignments; });
    AddColumn<vtkIntArray>(fd, A::StepDroppedAttempts, steps, [](const polycube::StepReport& s) { return s.droppedAttempts; });
    AddColumn<vtkDoubleArray>(fd, A::StepObjective, steps, [](const polycube::StepReport& s) { return s.objective; });
    AddColumn<vtkDoubleArray>(fd, A::StepBound, steps, [](const polycube::StepReport& s) { return s.bound; });
    AddColumn<vtkDoubleArray>(fd, A::StepGap, steps, [](const polycube::StepReport& s) { return s.gap; });
    AddColumn<vtkStringArray>(fd, A::StepStatus, steps, [](const polycube::StepReport& s) {
      return s.status + (s.proven ? "" : " (not proven)");
    });
    AddColumn<vtkIntArray>(fd, A::StepNodes, steps, [](const polycube::StepReport& s) { return static_cast<int>(s.nodes); });
    AddColumn<vtkDoubleArray>(fd, A::StepSeconds, steps, [](const polycube::StepReport& s) { return s.seconds; });
    AddColumn<vtkDoubleArray>(fd, A::StepDistance, steps, [](const polycube::StepReport& s) { return s.distance; });
    AddColumn<vtkIntArray>(fd, A::StepAccepted, steps, [](const polycube::StepReport& s) { return s.accepted ? 1 : 0; });
    AddColumn<vtkStringArray>(fd, A::StepValidation, steps, [](const polycube::StepReport& s) { return s.validation; });
    PolycubeVTK::AddFieldDouble(fd, A::TotalAlignments, result.totalAlignments);
    PolycubeVTK::AddFieldDouble(fd, A::TotalSeconds, result.totalSeconds);
    PolycubeVTK::AddFieldDouble(fd, A::Valid, result.valid ? 1 : 0);
    PolycubeVTK::AddFieldDouble(fd, A::KeptAlignments, static_cast<double>(result.kept.size()));
    PolycubeVTK::AddFieldDouble(fd, A::InputPatches, Patches(pc, polycube::GridMode::CornerPlanes));
    PolycubeVTK::AddFieldDouble(fd, A::OutputPatches, Patches(result.polycube, polycube::GridMode::UnitGrid));
    if (result.hasQuantized)
    {
      PolycubeVTK::AddFieldDouble(fd, A::QuantizedPatches, result.quantizedPatches);
      PolycubeVTK::AddFieldDouble(fd, A::OptimizedPatches, result.optimizedPatches);
    }
    PolycubeVTK::AddFieldInts(fd, A::OutputIsQuantized, { result.outputIsQuantized ? 1 : 0 });
    surface->GetFieldData()->PassData(fd);
    for (const auto& w : result.warnings)
      vtkWarningMacro(<< w);
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    surface->Initialize();
    quantized->Initialize();
    vtkErrorMacro(<< "alignment failed: " << e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}
