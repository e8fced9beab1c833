#include "vtkQuadGrid.h"

#include "Common/Error.h"
#include "PolycubeArrayNames.h"
#include "PolycubeStructure.h"
#include "PolycubeVTKConversion.h"
#include "Layout/BaseComplex.h"
#include "Layout/LayoutTransfer.h"
#include "Layout/QuadLayout.h"
#include "Layout/QuadMesh.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <limits>
#include <stdexcept>

vtkStandardNewMacro(vtkQuadGrid);

// The wrapper's enumerations are the library's, value for value.
static_assert(vtkQuadGrid::UnitGrid == static_cast<int>(polycube::GridMode::UnitGrid), "vtkQuadGrid::UnitGrid is the library's value");
static_assert(vtkQuadGrid::CornerPlanes == static_cast<int>(polycube::GridMode::CornerPlanes), "vtkQuadGrid::CornerPlanes is the library's value");
static_assert(vtkQuadGrid::Graded == static_cast<int>(polycube::GridMode::Graded), "vtkQuadGrid::Graded is the library's value");

vtkQuadGrid::vtkQuadGrid()
  : GridMode(static_cast<int>(polycube::kDefaultGridMode))
{
  this->SetNumberOfOutputPorts(2);
}

void vtkQuadGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridMode: " << ChoiceName(this->GridMode, polycube::kGridModeNames) << "\n";
  os << indent << "OutputQuads: " << this->OutputQuads << "\n";
}

std::string vtkQuadGrid::FailurePrefix(bool) const
{
  return "quad grid failed";
}

namespace
{
// The separatrices as polylines (world coordinates), with SeparatrixId.
void WriteSeparatrices(const polycube::BaseComplex& layout, const polycube::GridMapping& grid, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> separatrixId;
  separatrixId->SetName(PolycubeArrays::SeparatrixId);
  for (size_t s = 0; s < layout.separatrices.size(); ++s)
  {
    const auto& chain = layout.separatrices[s];
    lines->InsertNextCell(static_cast<vtkIdType>(chain.size()));
    for (const polycube::Vec3& p : chain)
      lines->InsertCellPoint(points->InsertNextPoint(grid.ToWorld(p).data()));
    separatrixId->InsertNextValue(static_cast<int>(s));
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(separatrixId);
}

// Each quad-mesh point's place on the input polycube (world), through its first quad's face: where
// vtkLayoutTransfer starts from. Returns the points that fell in no triangle of their face.
int WriteInputPolycubePoints(const PolycubeStructure& structure, const polycube::QuadMesh& mesh, vtkPolyData* quads)
{
  std::vector<int> pointFace(mesh.points.size(), -1);
  for (size_t q = 0; q < mesh.quads.size(); ++q)
    for (int p : mesh.quads[q])
      if (pointFace[static_cast<size_t>(p)] < 0)
        pointFace[static_cast<size_t>(p)] = mesh.quadFace[q];
  int unlocated = 0;
  const std::vector<polycube::Vec3> places = InputPolycubePlaces(structure, mesh.points, pointFace, unlocated);
  quads->GetPointData()->AddArray(PolycubeVTK::Vec3Array(PolycubeArrays::InputPolycubePoint, places));
  return unlocated;
}

// The quad mesh with each quad's patch (world coordinates); returns the number of quads.
vtkIdType WriteQuads(const PolycubeStructure& structure, polycube::GridMode mode, int64_t patches, vtkPolyData* quads,
  int& nonRectangular, int& unlocated)
{
  const polycube::Polycube& pc = structure.cube;
  const polycube::GridMapping& grid = structure.grid;
  namespace A = PolycubeArrays;
  const polycube::QuadMesh mesh = polycube::BuildQuadMesh(pc, mode);
  const polycube::QuadLayout layout = polycube::ComputeQuadLayout(mesh);
  if (layout.numberOfPatches != patches)
    throw std::logic_error(polycube::Message("internal error: the quad mesh has ", layout.numberOfPatches,
      " patches, the layout ", patches, "; please report this polycube"));
  nonRectangular = layout.nonRectangularPatches;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), grid.ToWorld(mesh.points[i]).data());
  vtkNew<vtkCellArray> cells;
  for (const auto& q : mesh.quads)
  {
    const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
    cells->InsertNextCell(4, ids);
  }
  quads->SetPoints(points);
  quads->SetPolys(cells);
  const vtkIdType nQuads = static_cast<vtkIdType>(mesh.quads.size());
  vtkNew<vtkIntArray> patchId, patchColor, faceId;
  patchId->SetName(A::PatchId);
  patchColor->SetName(A::PatchColor);
  faceId->SetName(A::FaceId);
  for (auto* a : { patchId.Get(), patchColor.Get(), faceId.Get() })
    a->SetNumberOfTuples(nQuads);
  for (vtkIdType q = 0; q < nQuads; ++q)
  {
    patchId->SetValue(q, layout.patchOfQuad[q]);
    patchColor->SetValue(q, layout.patchColor[layout.patchOfQuad[q]]);
    faceId->SetValue(q, mesh.quadFace[q]);
  }
  quads->GetCellData()->AddArray(patchId);
  quads->GetCellData()->AddArray(patchColor);
  quads->GetCellData()->AddArray(faceId);
  // What to colour by (the macro uses it): a greedy patch colouring, neighbouring patches differ.
  quads->GetCellData()->SetActiveScalars(A::PatchColor);
  const vtkIdType nPoints = static_cast<vtkIdType>(mesh.points.size());
  vtkNew<vtkIntArray> valence, singular;
  valence->SetName(A::Valence);
  singular->SetName(A::Singular);
  valence->SetNumberOfTuples(nPoints);
  singular->SetNumberOfTuples(nPoints);
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    valence->SetValue(p, layout.valence[p]);
    singular->SetValue(p, layout.valence[p] != 4 ? 1 : 0);
  }
  quads->GetPointData()->AddArray(valence);
  quads->GetPointData()->AddArray(singular);
  unlocated = WriteInputPolycubePoints(structure, mesh, quads);
  return nQuads;
}
}

void vtkQuadGrid::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* quads = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* separatrices = vtkPolyData::GetData(outputVector, 1);
  CheckChoice("GridMode", this->GridMode, polycube::kGridModeNames);
  namespace A = PolycubeArrays;
  PolycubeStructure structure;
  structure.Read(input);
  const polycube::BaseComplex layout = polycube::ComputeBaseComplex(structure.cube, true);
  if (layout.numberOfPatches > std::numeric_limits<int>::max())
    throw polycube::InputError(polycube::Message("the layout has ", layout.numberOfPatches, " patches, more than "
      "the NumberOfPatches array holds"));
  this->ReportProgress(0.3, "layout counted");
  WriteSeparatrices(layout, structure.grid, separatrices);
  vtkIdType nQuads = 0;
  int nonRectangular = 0, unlocated = 0;
  if (this->OutputQuads)
  {
    nQuads = WriteQuads(structure, static_cast<polycube::GridMode>(this->GridMode), layout.numberOfPatches, quads,
      nonRectangular, unlocated);
    this->ReportProgress(0.9, "quads built");
  }
  vtkFieldData* fd = quads->GetFieldData();
  fd->PassData(input->GetFieldData());
  PolycubeVTK::AddFieldInts(fd, A::NumberOfPatches, { static_cast<int>(layout.numberOfPatches) });
  PolycubeVTK::AddFieldInts(fd, A::NumberOfSingularVertices, { layout.numberOfSingular });
  PolycubeVTK::AddFieldInts(fd, A::NumberOfSeparatrices, { static_cast<int>(layout.numberOfSeparatrices) });
  PolycubeVTK::AddFieldInts(fd, A::NumberOfQuads, { static_cast<int>(nQuads) });
  PolycubeVTK::AddFieldInts(fd, A::NonRectangularPatches, { nonRectangular });
  PolycubeVTK::AddFieldInts(fd, A::InputMapUnlocated, { unlocated });
  separatrices->GetFieldData()->PassData(fd);
  if (nonRectangular > 0)
    vtkWarningMacro(<< nonRectangular << " of " << layout.numberOfPatches << " patches are not topological rectangles");
}
