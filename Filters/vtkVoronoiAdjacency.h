/**
 * @class   vtkVoronoiAdjacency
 * @brief   The candidate alignments of a polycube: neighbouring planes, or corners whose 3D Voronoi cells
 *          share a face.
 *
 * CandidateMode PlaneOrder (default; the candidates of vtkAlignmentSolve's PlaneMerge method): along each
 * axis, every two neighbouring planes (distinct corner coordinates) are a candidate, one Attract pair each
 * (a corner of the lower plane and the nearest corner of the upper one), whatever the Voronoi diagram says:
 * the alignments the thesis's method misses when the corners are far apart across the other axes (its
 * figure 8.1). The Voronoi edges are still computed for port 1.
 *
 * CandidateMode Voronoi (the thesis's 4.1.2; vtkAlignmentSolve's Thesis method): input a polycube structure
 * (vtkPolycubeExtract's first output, or a later filter's). Computes the 3D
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
  enum CandidateModes
  {
    Voronoi = 0,
    PlaneOrder = 1
  };
  ///@{
  /// PlaneOrder (1, default): every two neighbouring planes along each axis; Voronoi (0): the thesis's
  /// Voronoi adjacency.
  vtkSetMacro(CandidateMode, int);
  vtkGetMacro(CandidateMode, int);
  void SetCandidateModeToVoronoi() { this->SetCandidateMode(Voronoi); }
  void SetCandidateModeToPlaneOrder() { this->SetCandidateMode(PlaneOrder); }
  ///@}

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

  int CandidateMode; // default: the library's polycube::kDefaultCandidateMode
  double BoxPadding; // default: the library's polycube::kDefaultBoxPadding

private:
  vtkVoronoiAdjacency(const vtkVoronoiAdjacency&) = delete;
  void operator=(const vtkVoronoiAdjacency&) = delete;
};

#endif
