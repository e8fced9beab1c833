#include "vtkAlignmentSolve.h"

#include "Alignment/AlignmentOptimizer.h"
#include "Alignment/PlaneMerge.h"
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

vtkStandardNewMacro(vtkAlignmentSolve);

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

// The plane-merging search on the structure (grid units), within the distance the filter asks.
polycube::AlignmentResult MergeWithin(vtkAlignmentSolve* f, const PolycubeStructure& structure,
  const polycube::Polycube& input, double maxDistanceWorld, const std::function<void(double, const std::string&)>& progress)
{
  polycube::PlaneMergeOptions options;
  options.maxDistance = maxDistanceWorld / structure.grid.spacing;
  options.timeLimitSeconds = f->GetSolverTimeLimit();
  options.useTetGen = f->GetValidateWithTetGen();
  return polycube::MergePlanes(input, structure.pairs.empty() ? nullptr : &structure.pairs,
    structure.guards.empty() ? nullptr : &structure.guards, options, progress);
}

int FieldInt(vtkPolyData* data, const char* name, int otherwise)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? static_cast<int>(a->GetComponent(0, 0)) : otherwise;
}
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
  // The optimisation measures against the input polycube: the structure's input positions.
  polycube::Polycube& pc = structure.cube;
  for (size_t i = 0; i < pc.corners.size(); ++i)
    pc.corners[i].position = structure.inputGrid[i];
  for (auto& f : pc.faces)
    f.coordinate = pc.corners[f.loops[0][0]].position[polycube::LabelAxis(f.label)];
  // Every property is checked, whichever method uses it: an absurd value is an error, not ignored.
  const polycube::AlignmentOptions thesisOptions = OptionsOf(this);
  polycube::CheckAlignmentOptions(thesisOptions);
  polycube::CheckParameter("MaxDistance", this->MaxDistance, polycube::DistanceRange::value);
  const double diagonal = polycube::PolycubeDiagonal(pc) * structure.grid.spacing; // world units
  const double maxDistance = this->MaxDistanceUnit == PercentOfDiagonal ? this->MaxDistance / 100.0 * diagonal
                                                                       : this->MaxDistance;
  const auto progress = [this](double fraction, const std::string& message) { this->ReportProgress(fraction, message); };

  polycube::AlignmentResult result;
  std::vector<std::string> notes;
  if (this->Method == PlaneMerge)
    result = MergeWithin(this, structure, pc, maxDistance, progress);
  else
  {
    // The thesis's step 1 takes the upstream pairs only when they are its own (Voronoi) candidates.
    const bool voronoi = FieldInt(input, A::CandidateMode, 0) == static_cast<int>(polycube::CandidateMode::Voronoi);
    if (!voronoi && !structure.pairs.empty())
      notes.push_back("the input's candidates are not Voronoi pairs: the Thesis method computed its own");
    const bool usePairs = voronoi && !structure.pairs.empty();
    result = polycube::OptimizeAlignment(pc, usePairs ? &structure.pairs : nullptr,
      structure.dummies.empty() ? nullptr : &structure.dummies, thesisOptions, progress);
  }
  result.warnings.insert(result.warnings.begin(), notes.begin(), notes.end());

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
  PolycubeVTK::AddFieldDouble(fd, A::MaxDistance, this->Method == PlaneMerge ? maxDistance : -1.0);
  surface->GetFieldData()->PassData(fd);
  for (const auto& w : result.warnings)
    vtkWarningMacro(<< w);
}
