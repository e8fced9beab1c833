#include "vtkVoxelPolycube.h"

#include "Common/Error.h"
#include "PolycubeArrayNames.h"
#include "PolycubeFilterRanges.h"
#include "PolycubeVTKConversion.h"
#include "Polycube/VoxelPolycube.h"

#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkVoxelPolycube);

// The wrapper's enumerations are the library's, value for value.
static_assert(vtkVoxelPolycube::Uniform == static_cast<int>(polycube::VoxelLattice::Uniform), "vtkVoxelPolycube::Uniform is the library's value");
static_assert(vtkVoxelPolycube::Quantiles == static_cast<int>(polycube::VoxelLattice::Quantiles), "vtkVoxelPolycube::Quantiles is the library's value");

vtkVoxelPolycube::vtkVoxelPolycube()
{
  const polycube::VoxelOptions defaults;
  this->Resolution = defaults.resolution;
  this->Lattice = static_cast<int>(defaults.lattice);
  this->PlaneJitter = defaults.planeJitter;
  this->RandomSeed = static_cast<int>(defaults.seed);
  this->Triangulate = defaults.triangulate;
}

polycubeDefineRangeMacro(vtkVoxelPolycube, Resolution, polycube::VoxelRange::resolution);
polycubeDefineRangeMacro(vtkVoxelPolycube, PlaneJitter, polycube::VoxelRange::planeJitter);

namespace
{
const std::vector<const char*> kLatticeNames{ "Uniform", "Quantiles" }; // in value order
} // namespace

void vtkVoxelPolycube::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Lattice: " << ChoiceName(this->Lattice, kLatticeNames) << "\n";
  os << indent << "PlaneJitter: " << this->PlaneJitter << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "Triangulate: " << this->Triangulate << "\n";
}

std::string vtkVoxelPolycube::FailurePrefix(bool) const
{
  return "voxel polycube failed";
}

void vtkVoxelPolycube::Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  CheckChoice("Lattice", this->Lattice, kLatticeNames);
  const polycube::SurfaceMesh mesh = PolycubeVTK::ToSurfaceMesh(input, nullptr);
  polycube::VoxelOptions options;
  options.resolution = this->Resolution;
  options.planeJitter = this->PlaneJitter;
  options.lattice = static_cast<polycube::VoxelLattice>(this->Lattice);
  options.seed = static_cast<uint64_t>(static_cast<uint32_t>(this->RandomSeed));
  options.triangulate = this->Triangulate;
  polycube::VoxelReport report;
  const polycube::SurfaceMesh polycube = polycube::MakeVoxelPolycube(mesh, options, &report);
  PolycubeVTK::FromSurfaceMesh(polycube, output);
  namespace A = PolycubeArrays;
  vtkNew<vtkIntArray> size, solid, repair, planes, meshGenus, polycubeGenus;
  meshGenus->SetName(A::MeshGenus);
  meshGenus->InsertNextValue(report.meshGenus);
  polycubeGenus->SetName(A::VoxelPolycubeGenus);
  polycubeGenus->InsertNextValue(report.polycubeGenus);
  if (report.meshGenus != report.polycubeGenus)
    vtkWarningMacro(<< "the voxel polycube has genus " << report.polycubeGenus << ", the mesh genus "
                    << report.meshGenus << ": at this Resolution (" << this->Resolution
                    << ") the lattice closes a hole or opens a thin wall; a larger Resolution keeps the shape's topology");
  size->SetName(A::VoxelGridSize);
  size->SetNumberOfComponents(3);
  size->InsertNextTypedTuple(report.gridSize);
  solid->SetName(A::SolidVoxels);
  solid->InsertNextValue(static_cast<int>(report.solidVoxels));
  repair->SetName(A::RepairVoxels);
  repair->InsertNextValue(static_cast<int>(report.repairVoxels));
  planes->SetName(A::JitterPlanes);
  planes->InsertNextValue(report.jitterPlanes);
  for (auto* a : { size.Get(), solid.Get(), repair.Get(), planes.Get(), meshGenus.Get(), polycubeGenus.Get() })
    output->GetFieldData()->AddArray(a);
}
