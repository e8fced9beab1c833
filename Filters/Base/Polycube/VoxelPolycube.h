// Any closed mesh -> a polycube: voxelize, repair non-manifold voxel configurations, extract the boundary,
// and optionally move each face plane by a small random offset (the misalignments of real polycube maps).
#pragma once

#include "Common/ParameterRange.h"
#include "Mesh/SurfaceMesh.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace polycube
{

// A rectilinear voxel grid: voxel (i, j, k) spans [lines[0][i], lines[0][i+1]] x ... .
struct VoxelGrid
{
  std::vector<double> lines[3];
  std::vector<uint8_t> filled; // 1 = solid; index = i + n0 * (j + n1 * k)

  int Size(int axis) const { return static_cast<int>(this->lines[axis].size()) - 1; }
  size_t Index(int i, int j, int k) const
  {
    return static_cast<size_t>(i) + static_cast<size_t>(this->Size(0)) *
      (static_cast<size_t>(j) + static_cast<size_t>(this->Size(1)) * static_cast<size_t>(k));
  }
  bool Filled(int i, int j, int k) const
  {
    if (i < 0 || j < 0 || k < 0 || i >= this->Size(0) || j >= this->Size(1) || k >= this->Size(2))
      return false;
    return this->filled[this->Index(i, j, k)] != 0;
  }
};

// The voxel lattice: uniform cubes, or lines at quantiles of the mesh's vertex coordinates along each axis
// (uneven spacing: the planes of the polycube lie on no uniform lattice, as in real polycube maps).
enum class VoxelLattice : int
{
  Uniform = 0,
  Quantiles = 1
};

struct VoxelOptions
{
  int resolution = 12;       // voxels along the longest side of the input's bounding box (Quantiles: per axis)
  VoxelLattice lattice = VoxelLattice::Uniform;
  double planeJitter = 0.0;  // max random offset of each face plane, in voxels (Quantiles: of its smaller
                             // neighbouring interval); must be < 0.5
  uint64_t seed = 1;         // of the offsets (deterministic)
  bool triangulate = true;   // split each boundary square in two triangles
};

// The accepted ranges (MakeVoxelPolycube checks them).
namespace VoxelRange
{
constexpr ParameterRange resolution{ 1, 1024 };
// Larger offsets could move a plane past its neighbour on the voxel lattice and fold the polycube.
constexpr ParameterRange planeJitter{ 0.0, 0.5, true, false };
}

struct VoxelReport
{
  int gridSize[3] = { 0, 0, 0 };
  long solidVoxels = 0;
  long droppedComponentVoxels = 0; // solid voxels outside the largest connected piece
  long filledCavityVoxels = 0;     // enclosed empty voxels made solid
  long repairVoxels = 0;           // voxels added to remove non-manifold edges and vertices
  int jitterPlanes = 0;            // independent planes that got an offset
  // The genus of the mesh (its points merged, as one closed piece: (2 - Euler characteristic) / 2; -1 when
  // that is not a whole number) and of the voxel polycube: they differ when the lattice is too coarse for a
  // hole (closed) or a thin wall (opened).
  int meshGenus = -1;
  int polycubeGenus = -1;
};

// (2 - chi) / 2 of a closed surface of one piece, from its Euler characteristic chi; -1 when chi is odd.
int GenusOfEulerCharacteristic(int chi);

// Marks voxels whose centres are inside the closed mesh (parity of crossings along z): on a uniform lattice
// of `resolution` cubes along the longest side, or on given increasing lines per axis.
VoxelGrid VoxelizeSurface(const SurfaceMesh& closedMesh, int resolution);
VoxelGrid VoxelizeOnLines(const SurfaceMesh& closedMesh, const std::vector<double> lines[3]);
// Lines at the quantiles 0, 1/resolution, ..., 1 of the mesh's vertex coordinates per axis, padded by one
// interval on each side.
std::array<std::vector<double>, 3> QuantileLattice(const SurfaceMesh& closedMesh, int resolution);

// Keeps the largest 6-connected solid piece, fills cavities, and adds voxels until no edge or vertex of the
// boundary is non-manifold (every 2x2x2 block has 6-connected solid and empty parts).
void RepairVoxels(VoxelGrid& grid, VoxelReport* report);

// The boundary of the solid voxels, outward oriented (quads, or triangles when `triangulate`).
SurfaceMesh VoxelBoundary(const VoxelGrid& grid, bool triangulate);

// Moves each face plane of a polycube surface by an independent offset in (-maxOffset, maxOffset) (world
// units), keeping planes that share a point together. Returns the number of independent planes.
int JitterFacePlanes(SurfaceMesh& surface, double maxOffset, uint64_t seed);
// The same with an offset bound per plane (axis, coordinate): for planes on a lattice of uneven spacing.
int JitterFacePlanes(SurfaceMesh& surface, const std::function<double(int axis, double plane)>& maxOffset, uint64_t seed);

// A plane offset bound for JitterFacePlanes: `fraction` of the smaller lattice interval beside the plane.
std::function<double(int axis, double plane)> NeighbouringIntervalBound(const VoxelGrid& grid, double fraction);

// The whole generator. Throws InputError for bad parameters or when nothing is inside the mesh.
SurfaceMesh MakeVoxelPolycube(const SurfaceMesh& closedMesh, const VoxelOptions& options, VoxelReport* report);

} // namespace polycube
