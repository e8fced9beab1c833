#include "vtkHexGrid.h"

#include "Common/Error.h"
#include "Layout/HexBaseComplex.h"
#include "Layout/HexLattice.h"
#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "PolycubeStructure.h"
#include "PolycubeVTKConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <limits>

vtkStandardNewMacro(vtkHexGrid);

// The wrapper's enumerations are the library's, value for value.
static_assert(vtkHexGrid::UnitGrid == static_cast<int>(polycube::GridMode::UnitGrid), "vtkHexGrid::UnitGrid is the library's value");
static_assert(vtkHexGrid::CornerPlanes == static_cast<int>(polycube::GridMode::CornerPlanes), "vtkHexGrid::CornerPlanes is the library's value");
static_assert(vtkHexGrid::Graded == static_cast<int>(polycube::GridMode::Graded), "vtkHexGrid::Graded is the library's value");

vtkHexGrid::vtkHexGrid()
  : GridMode(static_cast<int>(polycube::kDefaultGridMode))
{
  this->SetNumberOfOutputPorts(3);
}

void vtkHexGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridMode: " << ChoiceName(this->GridMode, polycube::kGridModeNames) << "\n";
  os << indent << "OutputHexahedra: " << this->OutputHexahedra << "\n";
  os << indent << "SkipLargeLattices: " << this->SkipLargeLattices << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
}

polycubeDefineRangeMacro(vtkHexGrid, Resolution, polycube::HexLatticeRange::resolution);

std::string vtkHexGrid::FailurePrefix(bool) const
{
  return "hex grid failed";
}

int vtkHexGrid::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkPolyData" : "vtkUnstructuredGrid");
  return 1;
}

namespace
{
namespace A = PolycubeArrays;

vtkNew<vtkIntArray> IntArray(const char* name, vtkIdType n)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

vtkNew<vtkPoints> WorldPoints(const std::vector<polycube::Vec3>& gridPoints, const polycube::GridMapping& grid)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(gridPoints.size()));
  for (size_t i = 0; i < gridPoints.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), grid.ToWorld(gridPoints[i]).data());
  return points;
}

// The hexahedra with their blocks, and each boundary point's face and place on the input polycube (where
// vtkHexTransfer starts from). Returns the points that fell in no triangle of their face on the way.
int WriteHexahedra(const PolycubeStructure& structure, const polycube::HexLattice& mesh,
  const polycube::HexBaseComplex& complex, vtkUnstructuredGrid* output)
{
  const polycube::GridMapping& grid = structure.grid;
  const polycube::HexahedralMesh hexes = polycube::Hexahedra(mesh, &complex.blockOfCell);
  output->SetPoints(WorldPoints(hexes.points, grid));
  const std::vector<int> pointFace = polycube::HexPointFaces(structure.cube, mesh, hexes);
  int unlocated = 0;
  const std::vector<polycube::Vec3> onInput = InputPolycubePlaces(structure, hexes.points, pointFace, unlocated);
  output->GetPointData()->AddArray(PolycubeVTK::IntArray(A::SurfaceFaceId, pointFace));
  output->GetPointData()->AddArray(PolycubeVTK::Vec3Array(A::InputPolycubePoint, onInput));
  PolycubeVTK::SetHexahedra(output, hexes.hexahedra);
  const vtkIdType n = static_cast<vtkIdType>(hexes.hexahedra.size());
  auto blockId = IntArray(A::BlockId, n), blockColor = IntArray(A::BlockColor, n);
  for (vtkIdType h = 0; h < n; ++h)
  {
    const int b = hexes.references[static_cast<size_t>(h)] - 1;
    blockId->SetValue(h, b);
    blockColor->SetValue(h, complex.blockColor[static_cast<size_t>(b)]);
  }
  output->GetCellData()->AddArray(blockId);
  output->GetCellData()->AddArray(blockColor);
  output->GetCellData()->SetActiveScalars(A::BlockColor);
  return unlocated;
}

void WriteBlocks(const polycube::HexLattice& mesh, const polycube::HexBaseComplex& complex,
  const polycube::GridMapping& grid, vtkUnstructuredGrid* output)
{
  std::vector<polycube::Vec3> corners;
  std::vector<std::array<int, 8>> hexahedra;
  for (const polycube::HexBlock& b : complex.blocks)
  {
    const int first = static_cast<int>(corners.size());
    const int64_t x[2] = { b.low[0], b.high[0] }, y[2] = { b.low[1], b.high[1] }, z[2] = { b.low[2], b.high[2] };
    const int order[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    std::array<int, 8> hex;
    for (int c = 0; c < 8; ++c)
    {
      corners.push_back(mesh.lattice.Point(x[order[c][0]], y[order[c][1]], z[order[c][2]]));
      hex[c] = first + c;
    }
    hexahedra.push_back(hex);
  }
  output->SetPoints(WorldPoints(corners, grid));
  PolycubeVTK::SetHexahedra(output, hexahedra);
  const vtkIdType n = static_cast<vtkIdType>(complex.blocks.size());
  auto blockId = IntArray(A::BlockId, n), blockColor = IntArray(A::BlockColor, n), cells = IntArray(A::BlockCells, n);
  for (vtkIdType b = 0; b < n; ++b)
  {
    blockId->SetValue(b, static_cast<int>(b));
    blockColor->SetValue(b, complex.blockColor[static_cast<size_t>(b)]);
    cells->SetValue(b, static_cast<int>(complex.blocks[static_cast<size_t>(b)].cells));
  }
  output->GetCellData()->AddArray(blockId);
  output->GetCellData()->AddArray(blockColor);
  output->GetCellData()->AddArray(cells);
  output->GetCellData()->SetActiveScalars(A::BlockColor);
}

void WriteSingularEdges(const polycube::HexLattice& mesh, const polycube::HexBaseComplex& complex,
  const polycube::GridMapping& grid, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto valence = IntArray(A::Valence, static_cast<vtkIdType>(complex.singularRuns.size()));
  for (size_t r = 0; r < complex.singularRuns.size(); ++r)
  {
    const polycube::SingularRun& run = complex.singularRuns[r];
    auto end = run.start;
    end[run.axis] += run.length;
    const vtkIdType ids[2] = { points->InsertNextPoint(grid.ToWorld(mesh.lattice.Point(run.start[0], run.start[1], run.start[2])).data()),
      points->InsertNextPoint(grid.ToWorld(mesh.lattice.Point(end[0], end[1], end[2])).data()) };
    lines->InsertNextCell(2, ids);
    valence->SetValue(static_cast<vtkIdType>(r), run.valence);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(valence);
}

int Checked(int64_t value, const char* what)
{
  if (value > std::numeric_limits<int>::max())
    throw polycube::InputError(polycube::Message("the hex mesh has ", value, " ", what, ", more than an int array holds"));
  return static_cast<int>(value);
}
}

void vtkHexGrid::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* hexahedra = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* singular = vtkPolyData::GetData(outputVector, 1);
  vtkUnstructuredGrid* blocks = vtkUnstructuredGrid::GetData(outputVector, 2);
  CheckChoice("GridMode", this->GridMode, polycube::kGridModeNames);
  PolycubeStructure structure;
  structure.Read(input);
  polycube::CheckParameter("Resolution", this->Resolution, polycube::HexLatticeRange::resolution);
  if (this->Resolution > 0 && this->GridMode != Graded)
    throw polycube::InputError(polycube::Message("Resolution ", this->Resolution, " needs GridMode Graded (2); ",
      ChoiceName(this->GridMode, polycube::kGridModeNames), " takes Resolution 0"));
  // Without the hexahedra the blocks are counted on the corner planes, the cheapest lattice (same blocks).
  const polycube::GridMode mode =
    this->OutputHexahedra ? static_cast<polycube::GridMode>(this->GridMode) : polycube::GridMode::CornerPlanes;
  const double cellSize = mode == polycube::GridMode::Graded
    ? polycube::CellSizeForResolution(structure.cube, this->Resolution) : 1.0;
  const double cells = polycube::HexLatticeCells(structure.cube, mode, cellSize);
  vtkFieldData* fd = hexahedra->GetFieldData();
  fd->PassData(input->GetFieldData());
  PolycubeVTK::AddFieldDouble(fd, A::HexLatticeCells, cells);
  const bool skip = this->SkipLargeLattices && cells > static_cast<double>(polycube::kMaxHexLatticeCells);
  PolycubeVTK::AddFieldInts(fd, A::HexLatticeSkipped, { skip ? 1 : 0 });
  if (skip)
  {
    vtkWarningMacro(<< "the hex lattice would have " << cells << " cells, more than "
                    << polycube::kMaxHexLatticeCells << ": skipped (SkipLargeLattices), its blocks not counted");
    singular->GetFieldData()->PassData(fd);
    blocks->GetFieldData()->PassData(fd);
    return;
  }
  const polycube::HexLattice mesh = polycube::BuildHexLattice(structure.cube, mode, cellSize);
  this->ReportProgress(0.3, "hex cells classified");
  const polycube::HexBaseComplex complex = polycube::ComputeHexBaseComplex(mesh, true);
  this->ReportProgress(0.6, "blocks counted");
  WriteSingularEdges(mesh, complex, structure.grid, singular);
  WriteBlocks(mesh, complex, structure.grid, blocks);
  if (this->OutputHexahedra)
  {
    const int unlocated = WriteHexahedra(structure, mesh, complex, hexahedra);
    PolycubeVTK::AddFieldInts(fd, A::InputMapUnlocated, { unlocated });
    this->ReportProgress(0.9, "hexahedra built");
  }
  PolycubeVTK::AddFieldInts(fd, A::NumberOfBlocks, { Checked(complex.numberOfBlocks, "blocks") });
  PolycubeVTK::AddFieldInts(fd, A::NumberOfHexahedra,
    { this->OutputHexahedra ? Checked(complex.numberOfHexahedra, "hexahedra") : 0 });
  PolycubeVTK::AddFieldInts(fd, A::NumberOfSingularEdges, { Checked(complex.numberOfSingularEdges, "singular edges") });
  PolycubeVTK::AddFieldInts(fd, A::NumberOfSheets, { Checked(complex.numberOfSheets, "sheets") });
  singular->GetFieldData()->PassData(fd);
  blocks->GetFieldData()->PassData(fd);
}
