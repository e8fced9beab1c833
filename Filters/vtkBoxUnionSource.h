/**
 * @class   vtkBoxUnionSource
 * @brief   A generated polycube: a random union of boxes on an uneven lattice (genus 0 to 3).
 *
 * Boxes and rings (boxes with a hole through) on a lattice of Cells intervals per axis whose lengths vary
 * from 1% of a cell (thin slabs) to two cells, repaired into a closed manifold solid; its boundary has a
 * vertex at every lattice point (extra vertices along edges and inside faces), and every face plane is then
 * moved by a random offset of at most PlaneJitter of its smaller neighbouring interval. Genus >= 0 tries
 * seeds from RandomSeed on until the union has that genus. Deterministic. Output: the surface (triangles
 * unless Triangulate is off); field data Genus and RandomSeed (the seed used).
 */
#ifndef vtkBoxUnionSource_h
#define vtkBoxUnionSource_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkBoxUnionSource : public vtkPolycubeAlgorithm
{
public:
  static vtkBoxUnionSource* New();
  vtkTypeMacro(vtkBoxUnionSource, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Lattice intervals per axis.
  vtkSetMacro(Cells, int);
  vtkGetMacro(Cells, int);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetCellsMinValue();
  static double GetCellsMaxValue();
  ///@}

  ///@{
  /// Boxes and rings in the union.
  vtkSetMacro(Boxes, int);
  vtkGetMacro(Boxes, int);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetBoxesMinValue();
  static double GetBoxesMaxValue();
  ///@}

  ///@{
  /// The genus wanted (0 to 3), or -1 for any.
  vtkSetMacro(Genus, int);
  vtkGetMacro(Genus, int);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetGenusMinValue();
  static double GetGenusMaxValue();
  ///@}

  ///@{
  /// Probability that a lattice interval is a thin slab (1% of a cell).
  vtkSetMacro(ThinSlabs, double);
  vtkGetMacro(ThinSlabs, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetThinSlabsMinValue();
  static double GetThinSlabsMaxValue();
  ///@}

  ///@{
  /// Largest offset of a face plane, as a fraction of its smaller neighbouring lattice interval (< 0.5).
  vtkSetMacro(PlaneJitter, double);
  vtkGetMacro(PlaneJitter, double);
  /// The accepted range (values outside it are an error, not clamped).
  static double GetPlaneJitterMinValue();
  static double GetPlaneJitterMaxValue();
  ///@}

  ///@{
  /// Split every boundary square in two triangles.
  vtkSetMacro(Triangulate, bool);
  vtkGetMacro(Triangulate, bool);
  vtkBooleanMacro(Triangulate, bool);
  ///@}

  ///@{
  /// The first seed tried.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

protected:
  vtkBoxUnionSource();
  ~vtkBoxUnionSource() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  // Defaults: the library's polycube::BoxUnionOptions (set in the constructor).
  int Cells;
  int Boxes;
  int Genus;
  double ThinSlabs;
  double PlaneJitter;
  bool Triangulate;
  int RandomSeed;

private:
  vtkBoxUnionSource(const vtkBoxUnionSource&) = delete;
  void operator=(const vtkBoxUnionSource&) = delete;
};

#endif
