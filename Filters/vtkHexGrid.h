/**
 * @class   vtkHexGrid
 * @brief   The hex mesh of the volume a polycube bounds and its base-complex blocks, with block counts.
 *
 * vtkQuadGrid's volume twin. Input: a polycube structure (from vtkPolycubeExtract or vtkAlignmentSolve).
 * Every cell of the grid (GridMode, as in vtkQuadGrid: Graded by default, UnitGrid, CornerPlanes) inside
 * the polycube is a hexahedron. The base complex (polycube::ComputeHexBaseComplex): a hex-mesh edge is
 * singular on the boundary with valence != 2 or inside with valence != 4; separating sheets start at the
 * inner faces of the singular edges and grow within their plane across regular inner edges until they reach
 * a singular edge or the boundary; blocks are the connected components of hexahedra across the inner faces
 * not on a sheet. Every block is a cuboid of cells (checked every run); the number of blocks is the same in
 * every mode.
 *
 * Output port 0: vtkUnstructuredGrid of VTK_HEXAHEDRON cells in world coordinates; cell data BlockId,
 * BlockColor (active scalars); point data SurfaceFaceId (the polycube face of a boundary point's first quad,
 * as vtkQuadGrid's FaceId; -1 inside) and InputPolycubePoint (a boundary point's place on the input polycube,
 * where vtkHexTransfer starts from; inside: the point itself); field data NumberOfBlocks, NumberOfHexahedra, NumberOfSingularEdges,
 * NumberOfSheets, HexLatticeCells, HexLatticeSkipped (with OutputHexahedra off: no cells, the counts only).
 * Output port 1: the singular edges as lines (straight runs of one valence), cell data Valence (1 convex,
 * 3 concave).
 * Output port 2: the blocks as a coarse hex mesh, one VTK_HEXAHEDRON per block (its cuboid), cell data
 * BlockId, BlockColor, BlockCells.
 */
#ifndef vtkHexGrid_h
#define vtkHexGrid_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkHexGrid : public vtkPolycubeAlgorithm
{
public:
  static vtkHexGrid* New();
  vtkTypeMacro(vtkHexGrid, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The same modes as vtkQuadGrid.
  enum GridModes
  {
    UnitGrid = 0,
    CornerPlanes = 1,
    Graded = 2
  };

  ///@{
  /// Graded (2, default): the corner planes, each interval cut into equal cells of at most one grid unit;
  /// UnitGrid (0): unit cubes of an integer polycube (an error otherwise); CornerPlanes (1): the corner
  /// planes only (the coarsest hex mesh: one hexahedron per cell of the planes' grid inside).
  vtkSetMacro(GridMode, int);
  vtkGetMacro(GridMode, int);
  void SetGridModeToUnitGrid() { this->SetGridMode(UnitGrid); }
  void SetGridModeToCornerPlanes() { this->SetGridMode(CornerPlanes); }
  void SetGridModeToGraded() { this->SetGridMode(Graded); }
  ///@}

  ///@{
  /// Graded: hexahedra along the polycube's longest side (each interval between corner planes cut into
  /// equal cells of at most longest side / Resolution); 0 (default): one per grid unit, as vtkQuadGrid.
  /// Other modes take 0 only. The blocks are the same at every resolution.
  vtkSetMacro(Resolution, int);
  vtkGetMacro(Resolution, int);
  static double GetResolutionMinValue();
  static double GetResolutionMaxValue();
  ///@}

  ///@{
  /// On: a lattice of more cells than the filter handles (polycube::kMaxHexLatticeCells, about 2.7e8) is
  /// skipped with a warning instead of an error: empty outputs, field data HexLatticeSkipped 1 (a jittered
  /// input's corner planes can make such a lattice; its blocks are then not counted). Default off.
  vtkSetMacro(SkipLargeLattices, bool);
  vtkGetMacro(SkipLargeLattices, bool);
  vtkBooleanMacro(SkipLargeLattices, bool);
  ///@}

  ///@{
  /// Build the hexahedra (port 0). Off: only the counts, the singular edges and the blocks. Default on.
  vtkSetMacro(OutputHexahedra, bool);
  vtkGetMacro(OutputHexahedra, bool);
  vtkBooleanMacro(OutputHexahedra, bool);
  ///@}

protected:
  vtkHexGrid();
  ~vtkHexGrid() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  int GridMode;
  bool OutputHexahedra = true;
  bool SkipLargeLattices = false;
  int Resolution = 0;

private:
  vtkHexGrid(const vtkHexGrid&) = delete;
  void operator=(const vtkHexGrid&) = delete;
};

#endif
