/**
 * @class   vtkVoronoiAdjacency
 * @brief   The candidate alignments of a polycube: corners whose 3D Voronoi cells share a face.
 *
 * Input: a polycube structure (vtkPolycubeExtract's first output, or a later filter's). Computes the 3D
 * Voronoi diagram of the corners (CGAL's exact-predicate Delaunay triangulation; edges whose Voronoi face has
 * zero area — co-spherical corners — are dropped, so the result does not depend on the corners' order), then
 * the thesis's selection (4.1.2): pairs that are the two ends of an edge, or that share an edge-neighbour,
 * are dropped; a pair is kept only if its direction points into the solid at both ends (look-up tables 4.1-4.4
 * for three-face corners, a local point-in-solid test otherwise); each kept pair keeps the coordinates it is
 * level on (A') and attracts on its smallest non-zero delta, one partner per corner and coordinate.
 *
 * Output port 0: the structure plus every adjacency as a line cell (ElementType 3) with PairState, PairAxis,
 * PairDelta, PairAlignedAxes and ThesisColor (x red, y blue, z green, aligned or ignored orange); dummy edges
 * already present are kept. Output port 1: the Voronoi diagram's edges, clipped to the bounding box padded by
 * BoxPadding, in world coordinates.
 */
#ifndef vtkVoronoiAdjacency_h
#define vtkVoronoiAdjacency_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkVoronoiAdjacency : public vtkPolycubeAlgorithm
{
public:
  static vtkVoronoiAdjacency* New();
  vtkTypeMacro(vtkVoronoiAdjacency, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Padding of the box the Voronoi edges are clipped to, as a fraction of its diagonal. Range [0, 10];
  /// default 0.1.
  vtkSetMacro(BoxPadding, double);
  vtkGetMacro(BoxPadding, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetBoxPaddingMinValue();
  static double GetBoxPaddingMaxValue();
  ///@}

protected:
  vtkVoronoiAdjacency();
  ~vtkVoronoiAdjacency() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  double BoxPadding; // default: the library's polycube::kDefaultBoxPadding

private:
  vtkVoronoiAdjacency(const vtkVoronoiAdjacency&) = delete;
  void operator=(const vtkVoronoiAdjacency&) = delete;
};

#endif
