/**
 * @class   vtkPolycubeDistance
 * @brief   How far two surfaces are apart: their symmetric Hausdorff distance (CGAL, bounded error).
 *
 * Input ports 0 and 1: two surfaces (polygons, triangulated here), e.g. an input polycube and an optimised
 * one, or a polycube before and after its planes were jittered. The distance is CGAL's
 * Polygon_mesh_processing::bounded_error_symmetric_Hausdorff_distance, to within RelativeErrorBound times
 * input 0's bounding-box diagonal: the largest distance from a point of either surface to the other. Output:
 * input 0 (shallow copy) with field data HausdorffDistance (world units, CGAL's estimate, a lower bound),
 * HausdorffDistanceBound (estimate + error bound, an upper bound) and HausdorffDistancePercent (of input 0's
 * diagonal).
 */
#ifndef vtkPolycubeDistance_h
#define vtkPolycubeDistance_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkPolycubeDistance : public vtkPolycubeAlgorithm
{
public:
  static vtkPolycubeDistance* New();
  vtkTypeMacro(vtkPolycubeDistance, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The measurement's error bound, relative to input 0's bounding-box diagonal. Range (0, 0.1]; default
  /// 1e-5.
  vtkSetMacro(RelativeErrorBound, double);
  vtkGetMacro(RelativeErrorBound, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetRelativeErrorBoundMinValue();
  static double GetRelativeErrorBoundMaxValue();
  ///@}

  /// The second surface (port 1).
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkPolycubeDistance();
  ~vtkPolycubeDistance() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  double RelativeErrorBound;

private:
  vtkPolycubeDistance(const vtkPolycubeDistance&) = delete;
  void operator=(const vtkPolycubeDistance&) = delete;
};

#endif
