// The occupancy lattice of the volume a polycube bounds: every cell of its lattice (Layout/Lattice.h)
// inside the polycube is a hexahedron. Stored as one byte per lattice cell, so millions of cells stay cheap; the
// hexahedra themselves, with their points, are a HexahedralMesh (Mesh/HexahedralMesh.h, Hexahedra below).
#pragma once

#include "Common/ParameterRange.h"
#include "Layout/Lattice.h"
#include "Mesh/HexahedralMesh.h"
#include "Polycube/GridMapping.h"

#include <cstdint>
#include <vector>

namespace polycube
{

struct HexLattice
{
  PolycubeLattice lattice;
  std::vector<uint8_t> solid; // per lattice cell (i fastest, then j, then k): 1 inside the polycube
  int64_t numberOfHexahedra = 0;

  size_t Index(int64_t i, int64_t j, int64_t k) const
  {
    return static_cast<size_t>(i + this->lattice.size[0] * (j + this->lattice.size[1] * k));
  }
  // Cells outside the lattice are outside the polycube.
  bool Solid(int64_t i, int64_t j, int64_t k) const
  {
    return i >= 0 && j >= 0 && k >= 0 && i < this->lattice.size[0] && j < this->lattice.size[1] &&
      k < this->lattice.size[2] && this->solid[this->Index(i, j, k)] != 0;
  }
  // visit(i, j, k, index) for every cell inside, in lattice-cell order (the order of cell and block numbers).
  template <typename Visit>
  void ForEachSolidCell(Visit visit) const
  {
    const auto& size = this->lattice.size;
    for (int64_t k = 0; k < size[2]; ++k)
      for (int64_t j = 0; j < size[1]; ++j)
        for (int64_t i = 0; i < size[0]; ++i)
        {
          const size_t c = this->Index(i, j, k);
          if (this->solid[c])
            visit(i, j, k, c);
        }
  }
};

// HexGrid's Resolution: hexahedra along the polycube's longest side (Graded; 0: one per grid unit).
namespace HexLatticeRange
{
constexpr ParameterRange resolution{ 0, kMaxGridResolution };
}

// Graded's largest cell for `resolution` hexahedra along the polycube's longest side (1, the unit grid's, for 0).
double CellSizeForResolution(const Polycube& polycube, int resolution);

// The lattice cells at most this many (about 1.3 GB of hex mesh and layout work at most).
constexpr int64_t kMaxHexLatticeCells = int64_t(1) << 28;

// Cells are inside when the polycube's x faces cross the line through their centres an odd number of times
// before them, each crossing entering at a -x face and leaving at a +x face. Throws InputError when the
// lattice has more than kMaxHexLatticeCells cells (naming the mode that is coarser) or when the faces do not
// bound a solid (an invalid polycube).
// `cellSize`: MakeLattice's (Graded: the largest cell).
HexLattice BuildHexLattice(const Polycube& polycube, GridMode mode, double cellSize = 1.0);

// The number of lattice cells BuildHexLattice would classify (a double: it can be past any integer type).
double HexLatticeCells(const Polycube& polycube, GridMode mode, double cellSize = 1.0);

// The hexahedra (in lattice-cell order) with the lattice points they use, in the polycube's space; each
// hexahedron's reference is blockOfCell + 1 when given (per lattice cell), else 1.
HexahedralMesh Hexahedra(const HexLattice& mesh, const std::vector<int32_t>* blockOfCell = nullptr);

// Per point of `hexahedra` (Hexahedra of `mesh`, the lattice of `polycube`): the polycube face of its first quad
// in the quad mesh on the same lattice (BuildQuadMesh), as vtkQuadGrid gives its points; -1 inside.
std::vector<int> HexPointFaces(const Polycube& polycube, const HexLattice& mesh, const HexahedralMesh& hexahedra);

} // namespace polycube
