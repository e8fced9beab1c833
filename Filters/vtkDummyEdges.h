/**
 * @class   vtkDummyEdges
 * @brief   The alignment's anti-collapse guards: dummy vertices and edges of a polycube (thesis 4.2.5) and
 *          its plane guards.
 *
 * Input: a polycube structure (optionally already carrying the pairs of vtkVoronoiAdjacency, which are kept).
 * Every polycube edge is extended past each end along its axis until it first hits a face or an edge of the
 * polycube, inside or outside the solid (an AABB tree over the faces, so the cost grows near-linearly with
 * the number of edges); each hit is a dummy vertex, joined to the edge's end by a dummy edge. Rays that hit
 * nothing make no dummy. The solver then keeps each dummy edge at least one grid cell long and its dummy
 * vertex on the plane of the face it hit (the Thesis method). Also the plane guards: between two faces of
 * one axis that face each other (the solid or the outside between them), the planes that plane merging must
 * keep apart.
 *
 * Output: the structure with the dummy vertices appended as points (PointKind 1) and the dummy edges as
 * line cells (ElementType 4) with DummyAxis, DummySign, DummyFace, DummyOnEdge, DummySourceEdge; ThesisColor
 * black (figure 5.3); the plane guards as line cells (ElementType 5, two PointKind 2 points each) with
 * GuardAxis and GuardFaces, purple.
 */
#ifndef vtkDummyEdges_h
#define vtkDummyEdges_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkDummyEdges : public vtkPolycubeAlgorithm
{
public:
  static vtkDummyEdges* New();
  vtkTypeMacro(vtkDummyEdges, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkDummyEdges() = default;
  ~vtkDummyEdges() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

private:
  vtkDummyEdges(const vtkDummyEdges&) = delete;
  void operator=(const vtkDummyEdges&) = delete;
};

#endif
