#include "vtkHexTransfer.h"

#include "Common/Error.h"
#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "PolycubeModelInputs.h"
#include "PolycubeVTKConversion.h"
#include "Volume/HexMeshOnModel.h"
#include "Volume/HexPadding.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <map>

vtkStandardNewMacro(vtkHexTransfer);

vtkHexTransfer::vtkHexTransfer()
  : UntangleRounds(polycube::kDefaultUntangleRounds)
  , RelaxRounds(polycube::kDefaultRelaxRounds)
  , ReshapePasses(polycube::kDefaultReshapePasses)
  , ImproveSweeps(polycube::kDefaultImproveSweeps)
  , SmoothSweeps(polycube::kDefaultSmoothSweeps)
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(1);
}

polycubeDefineRangeMacro(vtkHexTransfer, UntangleRounds, polycube::HexOnModelRange::untangleRounds);
polycubeDefineRangeMacro(vtkHexTransfer, RelaxRounds, polycube::HexOnModelRange::relaxRounds);
polycubeDefineRangeMacro(vtkHexTransfer, ReshapePasses, polycube::HexOnModelRange::reshapePasses);
polycubeDefineRangeMacro(vtkHexTransfer, ImproveSweeps, polycube::HexOnModelRange::improveSweeps);
polycubeDefineRangeMacro(vtkHexTransfer, SmoothSweeps, polycube::HexOnModelRange::smoothSweeps);

void vtkHexTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "SlideBoundary: " << this->SlideBoundary << "\n";
  os << indent << "UntangleRounds: " << this->UntangleRounds << "\n";
  os << indent << "RelaxRounds: " << this->RelaxRounds << "\n";
  os << indent << "ReshapePasses: " << this->ReshapePasses << "\n";
  os << indent << "ImproveSweeps: " << this->ImproveSweeps << "\n";
  os << indent << "SmoothSweeps: " << this->SmoothSweeps << "\n";
}

std::string vtkHexTransfer::FailurePrefix(bool badInput) const
{
  return badInput ? "cannot carry the hex mesh into the model" : "hex transfer failed";
}

int vtkHexTransfer::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkHexTransfer::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkUnstructuredGrid");
  return 1;
}

namespace
{
namespace A = PolycubeArrays;
using PolycubeVTK::IntValues;
using PolycubeVTK::RequiredArray;

// The hex mesh as given: world positions, VTK_HEXAHEDRON cells, references BlockId + 1.
polycube::HexahedralMesh ReadHexahedra(vtkUnstructuredGrid* grid, const char* what)
{
  polycube::HexahedralMesh mesh;
  if (grid->GetNumberOfCells() == 0)
    throw polycube::InputError(polycube::Message(what, " has no hexahedra (HexGrid's OutputHexahedra off?)"));
  const std::vector<int> block = IntValues(RequiredArray(nullptr, grid->GetCellData(), A::BlockId, what));
  mesh.points.resize(static_cast<size_t>(grid->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
    grid->GetPoint(p, mesh.points[static_cast<size_t>(p)].data());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_HEXAHEDRON)
      throw polycube::InputError(polycube::Message(what, ": cell ", c, " is not a hexahedron"));
    grid->GetCellPoints(c, ids);
    std::array<int, 8> hex;
    for (int k = 0; k < 8; ++k)
      hex[k] = static_cast<int>(ids->GetId(k));
    mesh.hexahedra.push_back(hex);
    mesh.references.push_back(block[static_cast<size_t>(c)] + 1);
  }
  return mesh;
}
}

void vtkHexTransfer::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* hexData = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPolyData* modelData = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* surfaceData = vtkPolyData::GetData(inputVector[2], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!hexData || !modelData || !surfaceData)
    throw polycube::InputError("three inputs are needed: the hex mesh (HexGrid), the model, and the input polycube "
                               "surface (PolycubeExtract's second output)");
  polycube::CheckParameter("UntangleRounds", this->UntangleRounds, polycube::HexOnModelRange::untangleRounds);
  polycube::CheckParameter("RelaxRounds", this->RelaxRounds, polycube::HexOnModelRange::relaxRounds);
  polycube::CheckParameter("ReshapePasses", this->ReshapePasses, polycube::HexOnModelRange::reshapePasses);
  polycube::CheckParameter("ImproveSweeps", this->ImproveSweeps, polycube::HexOnModelRange::improveSweeps);
  polycube::CheckParameter("SmoothSweeps", this->SmoothSweeps, polycube::HexOnModelRange::smoothSweeps);
  const char* hexWhat = "the hex mesh (input 0, HexGrid's first output)";
  const polycube::HexahedralMesh polycubeSpace = ReadHexahedra(hexData, hexWhat);
  const std::vector<int> pointFace =
    IntValues(RequiredArray(nullptr, hexData->GetPointData(), A::SurfaceFaceId, hexWhat));
  vtkDataArray* onInputArray = RequiredArray(nullptr, hexData->GetPointData(), A::InputPolycubePoint, hexWhat);
  vtkDataArray* colorArray = hexData->GetCellData()->GetArray(A::BlockColor);
  PolycubeModelInputs inputs;
  inputs.Read(modelData, surfaceData);
  this->ReportProgress(0.1, "the model has the polycube's connectivity");

  // The boundary points placed on the model, as vtkLayoutTransfer places the quad layout's.
  const std::vector<char> boundary = polycube::BoundaryPoints(polycubeSpace);
  std::vector<int> boundaryIds, boundaryFaces;
  std::vector<polycube::Vec3> onInput;
  for (size_t p = 0; p < boundary.size(); ++p)
  {
    if (!boundary[p])
      continue;
    if (pointFace[p] < 0)
      throw polycube::InputError(polycube::Message(hexWhat, ": point ", p, " is on its boundary but has no "
        "SurfaceFaceId (a hex mesh of a solid other than the polycube?)"));
    boundaryIds.push_back(static_cast<int>(p));
    boundaryFaces.push_back(pointFace[p]);
    polycube::Vec3 q;
    onInputArray->GetTuple(static_cast<vtkIdType>(p), q.data());
    onInput.push_back(q);
  }
  const polycube::ModelPlacement placed = inputs.Place(onInput, boundaryFaces, hexWhat);
  std::vector<polycube::Vec3> onModel(polycubeSpace.points.size(), polycube::Vec3{ NAN, NAN, NAN });
  for (size_t i = 0; i < boundaryIds.size(); ++i)
    onModel[static_cast<size_t>(boundaryIds[i])] = placed.points[i];
  this->ReportProgress(0.2, polycube::Message("the hex mesh's ", boundaryIds.size(), " boundary points placed on "
    "the model; solving for its inner points..."));

  polycube::HexOnModelOptions options;
  options.padding = this->Padding;
  options.slideBoundary = this->SlideBoundary;
  options.untangleRounds = this->UntangleRounds;
  options.relaxRounds = this->RelaxRounds;
  options.reshapePasses = this->ReshapePasses;
  options.improveSweeps = this->ImproveSweeps;
  options.smoothSweeps = this->SmoothSweeps;
  // Progress: the boundary's rounds, the untangling's, the reshaping's passes, then the improvement's and the
  // mean's sweeps, in [0.2, 0.9].
  const polycube::HexOnModel result = polycube::CarryHexMeshToModel(polycubeSpace, onModel, inputs.model, options,
    [this](double fraction, const std::string& text) { this->ReportProgress(0.2 + 0.7 * fraction, text); });
  this->ReportProgress(0.9, polycube::Message("hex mesh on the model: ", result.mesh.hexahedra.size(),
    " hexahedra, scaled Jacobian min ", result.quality.minimum, ", mean ", result.quality.mean));

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(result.mesh.points.size()));
  for (size_t p = 0; p < result.mesh.points.size(); ++p)
    points->SetPoint(static_cast<vtkIdType>(p), result.mesh.points[p].data());
  output->SetPoints(points);
  PolycubeVTK::SetHexahedra(output, result.mesh.hexahedra);
  std::map<int, int> colorOfBlock;
  if (colorArray)
    for (vtkIdType c = 0; c < hexData->GetNumberOfCells(); ++c)
      colorOfBlock.emplace(polycubeSpace.references[static_cast<size_t>(c)] - 1,
        static_cast<int>(colorArray->GetComponent(c, 0)));
  std::vector<int> blockId, blockColor, padding;
  for (size_t h = 0; h < result.mesh.hexahedra.size(); ++h)
  {
    blockId.push_back(result.mesh.references[h] - 1);
    blockColor.push_back(colorArray ? colorOfBlock[blockId.back()] : blockId.back());
    padding.push_back(h >= polycubeSpace.hexahedra.size() ? 1 : 0);
  }
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(PolycubeVTK::IntArray(A::BlockId, blockId));
  cd->AddArray(PolycubeVTK::IntArray(A::BlockColor, blockColor));
  cd->AddArray(PolycubeVTK::DoubleArray(A::ScaledJacobian, result.quality.scaledJacobian));
  cd->AddArray(PolycubeVTK::IntArray(A::PaddingLayer, padding));
  cd->SetActiveScalars(A::BlockColor);

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(hexData->GetFieldData());
  PolycubeVTK::AddFieldInts(fd, A::NumberOfHexahedra, { static_cast<int>(result.mesh.hexahedra.size()) });
  PolycubeVTK::AddFieldDouble(fd, A::MinScaledJacobian, result.quality.minimum);
  PolycubeVTK::AddFieldDouble(fd, A::MeanScaledJacobian, result.quality.mean);
  PolycubeVTK::AddFieldInts(fd, A::InvertedHexahedra, { result.quality.inverted });
  PolycubeVTK::AddFieldDouble(fd, A::HarmonicMinScaledJacobian, result.harmonic.minimum);
  PolycubeVTK::AddFieldDouble(fd, A::HarmonicMeanScaledJacobian, result.harmonic.mean);
  PolycubeVTK::AddFieldInts(fd, A::HarmonicInvertedHexahedra, { result.harmonic.inverted });
  PolycubeVTK::AddFieldDouble(fd, A::UntangledMinScaledJacobian, result.untangled.minimum);
  PolycubeVTK::AddFieldDouble(fd, A::UntangledMeanScaledJacobian, result.untangled.mean);
  PolycubeVTK::AddFieldDouble(fd, A::ReshapedMinScaledJacobian, result.reshaped.minimum);
  PolycubeVTK::AddFieldDouble(fd, A::ReshapedMeanScaledJacobian, result.reshaped.mean);
  PolycubeVTK::AddFieldDouble(fd, A::ImprovedMinScaledJacobian, result.improved.minimum);
  PolycubeVTK::AddFieldDouble(fd, A::ImprovedMeanScaledJacobian, result.improved.mean);
  PolycubeVTK::AddFieldInts(fd, A::PaddingHexahedra, { result.paddingHexahedra });
  PolycubeVTK::AddFieldInts(fd, A::SlidingPoints, { result.slidingPoints });
  PolycubeVTK::AddFieldInts(fd, A::UntangleRounds, { result.untangleRounds });
  PolycubeVTK::AddFieldInts(fd, A::RelaxRounds, { result.relaxRounds });
  PolycubeVTK::AddFieldDouble(fd, A::RelaxLeastCornerBefore, result.relaxLeastBefore);
  PolycubeVTK::AddFieldDouble(fd, A::RelaxLeastCornerAfter, result.relaxLeastAfter);
  PolycubeVTK::AddFieldInts(fd, A::ReshapePasses, { result.reshapePasses });
  PolycubeVTK::AddFieldInts(fd, A::ImproveSweeps, { result.improveSweeps });
  PolycubeVTK::AddFieldInts(fd, A::ImproveMoves, { result.improveMoves });
  PolycubeVTK::AddFieldInts(fd, A::SmoothSweeps, { result.smoothSweeps });
  PolycubeVTK::AddFieldInts(fd, A::SmoothMoves, { result.smoothMoves });
  PolycubeVTK::AddFieldDouble(fd, A::ModelVolume, result.modelVolume);
  PolycubeVTK::AddFieldDouble(fd, A::HexMeshVolume, result.hexVolume);
  PolycubeVTK::AddFieldInts(fd, A::ModelUnlocatedPoints, { placed.unlocated });
  PolycubeVTK::AddFieldDouble(fd, A::ModelLocationDistance, placed.largestDistance);
  if (placed.unlocated > 0)
    vtkWarningMacro(<< placed.unlocated << " boundary points of the hex mesh fell in no triangle of their face on "
                    << "the polycube surface (at most " << placed.largestDistance << " away); the nearest was used");
}
