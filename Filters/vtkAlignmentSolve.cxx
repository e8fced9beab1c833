#include "vtkAlignmentSolve.h"

#include "Alignment/AlignmentRequest.h"
#include "Common/Error.h"
#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "Alignment/PolycubeValidation.h"
#include "PolycubeStructure.h"
#include "PolycubeVTKConversion.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <cmath>
#include <functional>
#include <utility>

vtkStandardNewMacro(vtkAlignmentSolve);

// The wrapper's enumerations are the library's, value for value.
static_assert(vtkAlignmentSolve::Thesis == static_cast<int>(polycube::AlignmentMethod::Thesis), "vtkAlignmentSolve::Thesis is the library's value");
static_assert(vtkAlignmentSolve::PlaneMerge == static_cast<int>(polycube::AlignmentMethod::PlaneMerge), "vtkAlignmentSolve::PlaneMerge is the library's value");
static_assert(vtkAlignmentSolve::World == static_cast<int>(polycube::DistanceUnit::World), "vtkAlignmentSolve::World is the library's value");
static_assert(vtkAlignmentSolve::PercentOfDiagonal == static_cast<int>(polycube::DistanceUnit::PercentOfDiagonal), "vtkAlignmentSolve::PercentOfDiagonal is the library's value");

vtkAlignmentSolve::vtkAlignmentSolve()
{
  this->SetNumberOfOutputPorts(4);
  this->Method = static_cast<int>(polycube::kDefaultAlignmentMethod);
  const polycube::DistanceLimit limit;
  this->MaxDistance = limit.value;
  this->MaxDistanceUnit = static_cast<int>(limit.unit);
  const polycube::AlignmentOptions defaults;
  this->Alpha = defaults.alpha;
  this->Beta = defaults.beta;
  this->MaxIterations = defaults.maxIterations;
  this->Iterations = defaults.iterations;
  this->RunFinalStep = defaults.finalStep;
  this->QuantizationReference = defaults.quantizedReference;
  this->KeepFewerPatches = defaults.keepFewerPatches;
  this->ValidateWithTetGen = defaults.useTetGen;
  this->SolverNodeLimit = static_cast<int>(defaults.nodeLimit);
  this->SolverTimeLimit = defaults.timeLimitSeconds;
}

polycubeDefineRangeMacro(vtkAlignmentSolve, MaxDistance, polycube::DistanceRange::value);
polycubeDefineRangeMacro(vtkAlignmentSolve, Alpha, polycube::AlignmentRange::alpha);
polycubeDefineRangeMacro(vtkAlignmentSolve, Beta, polycube::AlignmentRange::beta);
polycubeDefineRangeMacro(vtkAlignmentSolve, MaxIterations, polycube::AlignmentRange::maxIterations);
polycubeDefineRangeMacro(vtkAlignmentSolve, Iterations, polycube::AlignmentRange::iterations);
polycubeDefineRangeMacro(vtkAlignmentSolve, SolverNodeLimit, polycube::AlignmentRange::nodeLimit);
polycubeDefineRangeMacro(vtkAlignmentSolve, SolverTimeLimit, polycube::AlignmentRange::timeLimitSeconds);

namespace
{
// The enumeration properties' names, in value order.
const std::vector<const char*> kMethodNames{ "Thesis", "PlaneMerge" };
const std::vector<const char*> kMaxDistanceUnitNames{ "World", "PercentOfDiagonal" };
} // namespace

void vtkAlignmentSolve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << ChoiceName(this->Method, kMethodNames) << "\n";
  os << indent << "MaxDistance: " << this->MaxDistance << (this->MaxDistanceUnit == World ? " (world)" : " (% of the diagonal)") << "\n";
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

int vtkAlignmentSolve::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 3)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

std::string vtkAlignmentSolve::FailurePrefix(bool) const
{
  return "alignment failed";
}

namespace
{
// One column of the results table: a value per step.
template <typename ArrayT, typename Value>
vtkSmartPointer<vtkAbstractArray> Column(const char* name, const std::vector<polycube::StepReport>& steps, Value get)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  for (const auto& s : steps)
    a->InsertNextValue(get(s));
  return a.Get();
}

// The thesis's results table (chapter 6), one row per step.
// StepHausdorff in world units (`spacing`: world units per grid unit).
std::vector<vtkSmartPointer<vtkAbstractArray>> ResultsColumns(const std::vector<polycube::StepReport>& steps, double spacing)
{
  namespace A = PolycubeArrays;
  using S = polycube::StepReport;
  return {
    Column<vtkStringArray>(A::StepName, steps, [](const S& s) { return s.step; }),
    Column<vtkDoubleArray>(A::StepAlpha, steps, [](const S& s) { return s.alpha; }),
    Column<vtkDoubleArray>(A::StepBeta, steps, [](const S& s) { return s.beta; }),
    Column<vtkIntArray>(A::StepAttempts, steps, [](const S& s) { return s.attempts; }),
    Column<vtkIntArray>(A::StepAlignments, steps, [](const S& s) { return s.alignments; }),
    Column<vtkIntArray>(A::StepDroppedAttempts, steps, [](const S& s) { return s.droppedAttempts; }),
    Column<vtkDoubleArray>(A::StepObjective, steps, [](const S& s) { return s.objective; }),
    Column<vtkDoubleArray>(A::StepBound, steps, [](const S& s) { return s.bound; }),
    Column<vtkDoubleArray>(A::StepGap, steps, [](const S& s) { return s.gap; }),
    Column<vtkStringArray>(A::StepStatus, steps, [](const S& s) { return s.status + (s.proven ? "" : " (not proven)"); }),
    Column<vtkIntArray>(A::StepNodes, steps, [](const S& s) { return static_cast<int>(s.nodes); }),
    Column<vtkDoubleArray>(A::StepSeconds, steps, [](const S& s) { return s.seconds; }),
    Column<vtkDoubleArray>(A::StepWallSeconds, steps, [](const S& s) { return s.wallSeconds; }),
    Column<vtkIntArray>(A::StepSolves, steps, [](const S& s) { return s.solves; }),
    Column<vtkDoubleArray>(A::StepDistance, steps, [](const S& s) { return s.distance; }),
    Column<vtkIntArray>(A::StepPatches, steps, [](const S& s) { return static_cast<int>(s.patches); }),
    Column<vtkDoubleArray>(A::StepHausdorff, steps, [spacing](const S& s) { return s.hausdorff < 0 ? -1.0 : s.hausdorff * spacing; }),
    Column<vtkIntArray>(A::StepAccepted, steps, [](const S& s) { return s.accepted ? 1 : 0; }),
    Column<vtkStringArray>(A::StepValidation, steps, [](const S& s) { return s.validation; }),
  };
}

// The core's options from the filter's properties (throws polycube::InputError on a bad value).
polycube::AlignmentOptions OptionsOf(vtkAlignmentSolve* f)
{
  polycube::AlignmentOptions options;
  options.alpha = f->GetAlpha();
  options.beta = f->GetBeta();
  options.maxIterations = f->GetMaxIterations();
  options.iterations = f->GetIterations();
  options.finalStep = f->GetRunFinalStep();
  options.quantizedReference = f->GetQuantizationReference();
  options.keepFewerPatches = f->GetKeepFewerPatches();
  options.useTetGen = f->GetValidateWithTetGen();
  options.nodeLimit = f->GetSolverNodeLimit();
  options.timeLimitSeconds = f->GetSolverTimeLimit();
  options.modelPrefix = f->GetModelFileName();
  return options;
}

int FieldInt(vtkPolyData* data, const char* name, int otherwise)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? static_cast<int>(a->GetComponent(0, 0)) : otherwise;
}
} // namespace

int vtkAlignmentSolve::CandidateModeForMethod(int method)
{
  return static_cast<int>(polycube::CandidateModeFor(static_cast<polycube::AlignmentMethod>(method)));
}

void vtkAlignmentSolve::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* quantized = vtkPolyData::GetData(outputVector, 2);
  vtkTable* table = vtkTable::GetData(outputVector, 3);
  CheckChoice("Method", this->Method, kMethodNames);
  CheckChoice("MaxDistanceUnit", this->MaxDistanceUnit, kMaxDistanceUnitNames);
  namespace A = PolycubeArrays;
  PolycubeStructure structure;
  structure.Read(input);
  polycube::AlignmentRequest request;
  request.method = static_cast<polycube::AlignmentMethod>(this->Method);
  request.maxDistance = { this->MaxDistance, static_cast<polycube::DistanceUnit>(this->MaxDistanceUnit) };
  request.options = OptionsOf(this);
  request.pairs = std::move(structure.pairs); // read no more here
  request.pairsMode = static_cast<polycube::CandidateMode>(
    FieldInt(input, A::CandidateMode, static_cast<int>(polycube::CandidateMode::Voronoi)));
  request.dummies = std::move(structure.dummies);
  request.guards = std::move(structure.guards);
  const auto progress = [this](double fraction, const std::string& message) { this->ReportProgress(fraction, message); };
  const polycube::AlignmentRun run =
    polycube::Align(structure.cube, structure.inputGrid, structure.grid.spacing, request, progress);
  const polycube::AlignmentResult& result = run.result;
  const double diagonal = run.diagonal, maxDistance = run.maxDistance;

  PolycubeStructure optimized;
  optimized.grid = structure.grid;
  optimized.inputGrid = structure.inputGrid;
  optimized.cube = result.polycube;
  optimized.warnings = structure.warnings;
  optimized.warnings.insert(optimized.warnings.end(), result.warnings.begin(), result.warnings.end());
  optimized.Write(output);
  polycube::SurfaceMesh dense = polycube::PolycubeSurface(result.polycube);
  for (auto& p : dense.points)
    p = structure.grid.ToWorld(p);
  PolycubeVTK::FromSurfaceMesh(dense, surface);
  if (result.hasQuantized)
  {
    PolycubeStructure reference = optimized;
    reference.cube = result.quantized;
    reference.warnings.clear();
    reference.Write(quantized);
  }

  vtkFieldData* fd = output->GetFieldData();
  for (const auto& column : ResultsColumns(result.steps, structure.grid.spacing))
  {
    fd->AddArray(column);
    table->AddColumn(column);
  }
  PolycubeVTK::AddFieldDouble(fd, A::TotalAlignments, result.totalAlignments);
  PolycubeVTK::AddFieldDouble(fd, A::TotalSeconds, result.totalSeconds);
  PolycubeVTK::AddFieldDouble(fd, A::Valid, result.valid ? 1 : 0);
  PolycubeVTK::AddFieldDouble(fd, A::KeptAlignments, static_cast<double>(result.kept.size()));
  PolycubeVTK::AddFieldDouble(fd, A::InputPatches, result.inputPatches);
  PolycubeVTK::AddFieldDouble(fd, A::OutputPatches, result.outputPatches);
  PolycubeVTK::AddFieldDouble(fd, A::OptimizedPatches, result.optimizedPatches);
  if (result.hasQuantized)
    PolycubeVTK::AddFieldDouble(fd, A::QuantizedPatches, result.quantizedPatches);
  PolycubeVTK::AddFieldInts(fd, A::OutputIsQuantized, { result.outputIsQuantized ? 1 : 0 });
  PolycubeVTK::AddFieldInts(fd, A::Method, { this->Method });
  const double hausdorff = result.distance.estimate * structure.grid.spacing;
  PolycubeVTK::AddFieldDouble(fd, A::HausdorffDistance, hausdorff);
  PolycubeVTK::AddFieldDouble(fd, A::HausdorffDistancePercent, diagonal > 0 ? 100.0 * hausdorff / diagonal : 0.0);
  PolycubeVTK::AddFieldDouble(fd, A::MaxDistance, maxDistance);
  surface->GetFieldData()->PassData(fd);
  for (const auto& w : result.warnings)
    vtkWarningMacro(<< w);
}
