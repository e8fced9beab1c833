/**
 * @class   vtkQuadGrid
 * @brief   The quad mesh of a polycube and its coarse quad layout (base complex), with patch counts.
 *
 * Input: a polycube structure (from vtkPolycubeExtract or vtkAlignmentSolve). GridMode Graded (default) uses
 * the planes through the corners' distinct coordinates with each interval cut into equal cells of at most
 * one grid unit: any polycube, and on an integer polycube exactly the unit grid. UnitGrid makes every unit
 * square of every face of an integer polycube a quad (the thesis's computeQuadMesh); CornerPlanes uses only
 * the corner planes (the coarsest quad mesh). All three give the same patches: the layout depends only on
 * the planes' order.
 *
 * The layout (base complex) is computed from the faces and planes, without the quads (polycube::
 * ComputeBaseComplex): singular vertices (valence != 4), separatrices traced from each singular vertex along
 * each of its grid directions straight on until a singular vertex, and the patches they cut out; the number
 * of patches is the thesis's "# quad" (chapter 6), the same in both modes. The quads are built only when
 * OutputQuads is on (default); each gets its patch.
 *
 * Output port 0: the quad mesh in world coordinates; cell data PatchId, PatchColor (active scalars), FaceId;
 * point data Valence, Singular; field data NumberOfPatches, NumberOfSingularVertices, NumberOfSeparatrices,
 * NumberOfQuads, NonRectangularPatches (with OutputQuads off: no cells, the layout's field data only).
 * Output port 1: the separatrices as polylines in world coordinates (cell data SeparatrixId).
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
    CornerPlanes = 1,
    Graded = 2
  };

  ///@{
  /// Graded (2, default): the corner planes, each interval cut into equal cells of at most one grid unit
  /// (any polycube; on an integer polycube exactly the unit grid); UnitGrid (0): unit squares of an integer
  /// polycube (an error otherwise); CornerPlanes (1): the corner planes only (the coarsest quad mesh).
  vtkSetMacro(GridMode, int);
  vtkGetMacro(GridMode, int);
  void SetGridModeToUnitGrid() { this->SetGridMode(UnitGrid); }
  void SetGridModeToCornerPlanes() { this->SetGridMode(CornerPlanes); }
  void SetGridModeToGraded() { this->SetGridMode(Graded); }
  ///@}

  ///@{
  /// Build the quad mesh (port 0). Off: only the layout's counts and separatrices, at a cost that grows
  /// with the layout rather than with the quads (large inputs). Default on.
  vtkSetMacro(OutputQuads, bool);
  vtkGetMacro(OutputQuads, bool);
  vtkBooleanMacro(OutputQuads, bool);
  ///@}

protected:
  vtkQuadGrid();
  ~vtkQuadGrid() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  int GridMode;
  bool OutputQuads = true;

private:
  vtkQuadGrid(const vtkQuadGrid&) = delete;
  void operator=(const vtkQuadGrid&) = delete;
};

#endif
