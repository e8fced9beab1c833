/**
 * @class   vtkQuadGrid
 * @brief   The quad mesh of a polycube and its coarse quad layout (base complex), with patch counts.
 *
 * Input: a polycube structure (from vtkPolycubeExtract or vtkAlignmentSolve). GridMode UnitGrid (default)
 * makes every unit square of every face of the integer polycube a quad (thesis computeQuadMesh); GridMode
 * CornerPlanes uses as grid lines only the planes through the corners' distinct coordinates, which works
 * on a float polycube too and gives the input's layout without quantizing it. Both give the same patches
 * on an integer polycube.
 *
 * On the quad mesh: singular vertices (valence != 4), separatrices traced from each singular vertex along
 * each incident edge straight through regular vertices until a singular vertex, and patches (quads not
 * separated by a separatrix). The number of patches is the thesis's "# quad" (chapter 6).
 *
 * Output port 0: the quad mesh in world coordinates; cell data PatchId, PatchColor, FaceId; point data
 * Valence, Singular; field data NumberOfPatches, NumberOfSingularVertices, NumberOfQuads,
 * NonRectangularPatches. Output port 1: the separatrices as polylines (cell data SeparatrixId).
 */
#ifndef vtkQuadGrid_h
#define vtkQuadGrid_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkQuadGrid : public vtkPolycubeAlgorithm
{
public:
  static vtkQuadGrid* New();
  vtkTypeMacro(vtkQuadGrid, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum GridModes
  {
    UnitGrid = 0,
    CornerPlanes = 1
  };

  ///@{
  /// UnitGrid (0, default): unit squares of the integer polycube; CornerPlanes (1): corner planes only.
  vtkSetClampMacro(GridMode, int, UnitGrid, CornerPlanes);
  vtkGetMacro(GridMode, int);
  void SetGridModeToUnitGrid() { this->SetGridMode(UnitGrid); }
  void SetGridModeToCornerPlanes() { this->SetGridMode(CornerPlanes); }
  ///@}

protected:
  vtkQuadGrid();
  ~vtkQuadGrid() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  int GridMode = UnitGrid;

private:
  vtkQuadGrid(const vtkQuadGrid&) = delete;
  void operator=(const vtkQuadGrid&) = delete;
};

#endif
