/**
 * @class   vtkPolycubeExtract
 * @brief   Extracts the polycube structure (corners, edges, face loops) from a dense polycube surface.
 *
 * The first filter of the PolycubeLayout chain (thesis section 5.1, loadPolyCube). The input is any surface
 * whose cells are within AngleTolerance degrees of an axis: it is cleaned (coincident points merged,
 * degenerate cells dropped), checked to be one closed, manifold, consistently oriented surface (an inverted
 * one is reoriented, with a warning), and split into faces: edge-connected cells of one axis-and-sign label.
 * Corners are points where three or more faces meet; edges are the straight chains between them; each face
 * is bounded by an outer loop and hole loops of corners.
 *
 * Output port 0: the polycube structure (corners as points, edges as lines, face loops as polygons) with the
 * arrays of PolycubeArrayNames.h, and the grid mapping (GridSpacing, or GridResolution cells along the
 * longest side when GridSpacing is 0) that the later filters optimise on.
 * Output port 1: the cleaned surface with FaceId and FaceLabel per cell (colour it by FaceId).
 *
 * Input that is not a polycube fails with an error naming the problem and where; both outputs are then
 * empty, never half-valid.
 */
#ifndef vtkPolycubeExtract_h
#define vtkPolycubeExtract_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class vtkPolyData;

class POLYCUBELAYOUTFILTERS_EXPORT vtkPolycubeExtract : public vtkPolycubeAlgorithm
{
public:
  static vtkPolycubeExtract* New();
  vtkTypeMacro(vtkPolycubeExtract, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Largest angle, in degrees, between a cell's normal and the nearest axis. Range (0, 45); default 5.
  vtkSetMacro(AngleTolerance, double);
  vtkGetMacro(AngleTolerance, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetAngleToleranceMinValue();
  static double GetAngleToleranceMaxValue();
  ///@}

  /// Whether every cell normal of `surface` is within `angleToleranceDegrees` of an axis: a polycube as
  /// it is, or (false) an ordinary mesh for vtkPolycubeMap. The command line decides with it.
  static bool IsAxisAligned(vtkPolyData* surface, double angleToleranceDegrees);

  ///@{
  /// Points closer than this fraction of the bounding-box diagonal are merged. Range [0, 0.1]; default 1e-6.
  vtkSetMacro(MergeTolerance, double);
  vtkGetMacro(MergeTolerance, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetMergeToleranceMinValue();
  static double GetMergeToleranceMaxValue();
  ///@}

  ///@{
  /// Largest distance of a face's point from its plane, as a fraction of the diagonal. Range [0, 0.1];
  /// default 1e-3.
  vtkSetMacro(PlanarityTolerance, double);
  vtkGetMacro(PlanarityTolerance, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetPlanarityToleranceMinValue();
  static double GetPlanarityToleranceMaxValue();
  ///@}

  ///@{
  /// World units per grid cell of the integer grid; 0 (default) derives it from GridResolution.
  vtkSetMacro(GridSpacing, double);
  vtkGetMacro(GridSpacing, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetGridSpacingMinValue();
  static double GetGridSpacingMaxValue();
  ///@}

  ///@{
  /// Grid cells along the longest side of the bounding box, used when GridSpacing is 0. Range [1, 2^20];
  /// default 32.
  vtkSetMacro(GridResolution, int);
  vtkGetMacro(GridResolution, int);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetGridResolutionMinValue();
  static double GetGridResolutionMaxValue();
  ///@}

  ///@{
  /// On (with GridSpacing 0): GridResolution is raised, when needed, to the smallest resolution at which
  /// every two distinct planes of the polycube are at least a grid cell apart (a warning says so), so that
  /// the Thesis method's rounding keeps them apart. The structure's field data SmallestPlaneGap (grid cells)
  /// and GridResolutionUsed tell the grid it got. Default off: the Thesis method's quantization merges
  /// planes closer than a cell on purpose; on for a grid too coarse for the input (--hold-planes-apart).
  vtkSetMacro(HoldPlanesApart, bool);
  vtkGetMacro(HoldPlanesApart, bool);
  vtkBooleanMacro(HoldPlanesApart, bool);
  ///@}

protected:
  vtkPolycubeExtract();
  ~vtkPolycubeExtract() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  // Defaults: the library's polycube::ExtractionOptions and polycube::GridOptions (set in the constructor).
  double AngleTolerance;
  double MergeTolerance;
  double PlanarityTolerance;
  double GridSpacing;
  int GridResolution;
  bool HoldPlanesApart = false;

private:
  vtkPolycubeExtract(const vtkPolycubeExtract&) = delete;
  void operator=(const vtkPolycubeExtract&) = delete;
};

#endif
