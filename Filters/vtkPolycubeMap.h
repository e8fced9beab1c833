/**
 * @class   vtkPolycubeMap
 * @brief   The polycube map of an ordinary closed triangle mesh: the mesh deformed so that every triangle
 *          lies in an axis-aligned plane, with the same points and triangles as the model.
 *
 * Input: one closed, manifold piece of triangles or polygons, any genus, any scale (exact duplicate points
 * are merged, polygons split into triangles, an inward-facing surface reoriented; each is reported). Every
 * triangle gets a chart label by a graph cut (Fidelity: how far each normal may be from its axis; Compactness: how dear chart boundaries are,
 * cheap along sharp features; CGAL's alpha expansion), the labeling is repaired until its charts can be a
 * polycube's (RepairRounds at most; other Compactness values when SearchCompactness is on, and a
 * coarse mesh split in four when none maps it), and the mesh is deformed: the charts' planes ordered, their
 * boundaries straight and monotone, their insides embedded (polycube::MapToPolycube). A mesh the map cannot
 * do (a labeling that stays invalid, a triangle that stays flipped) is an error naming why and where.
 *
 * Output port 0: the polycube (a triangle of an X chart has three vertices with one x value, bit for bit).
 * Output port 1: the model, the input after the splits the map needed (the same surface), with the same
 * points and triangles in the same order as port 0: PolycubeExtract on port 0, the chain, and LayoutTransfer
 * with port 1 as its model give the layout on the user's mesh. Both carry the cell arrays ChartLabel (0..5:
 * +X, -X, +Y, -Y, +Z, -Z) and ChartId, and the field data NumberOfCharts, NumberOfCorners, NumberOfRepairs,
 * MapRepairs (one sentence each), FlippedTriangles (0), SplitEdges, AreaDistortionMean/Max and
 * AngleDistortionMean/Max (formulas in README.md), MapCompactness (the Compactness that mapped), InputWasPolycube (1: passed through, PassPolycubes).
 */
#ifndef vtkPolycubeMap_h
#define vtkPolycubeMap_h

#include "PolycubeLayoutFiltersModule.h"
#include "vtkPolycubeAlgorithm.h"

class POLYCUBELAYOUTFILTERS_EXPORT vtkPolycubeMap : public vtkPolycubeAlgorithm
{
public:
  static vtkPolycubeMap* New();
  vtkTypeMacro(vtkPolycubeMap, vtkPolycubeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Weight of each triangle's distance from its label's direction. Range (0, 1e6]; default 1.
  vtkSetMacro(Fidelity, double);
  vtkGetMacro(Fidelity, double);
  static double GetFidelityMinValue();
  static double GetFidelityMaxValue();
  ///@}

  ///@{
  /// Weight of the chart boundaries (their length, less along sharp features). Range [0, 1e6]; default 2.
  vtkSetMacro(Compactness, double);
  vtkGetMacro(Compactness, double);
  static double GetCompactnessMinValue();
  static double GetCompactnessMaxValue();
  ///@}

  ///@{
  /// On (default): when the labeling at Compactness gives no map, the map is tried again at Compactness
  /// times 1/2, 4, 1/4 and 2 in turn (the first that maps is kept; the repairs and the field data
  /// MapCompactness say which). Off: Compactness only.
  vtkSetMacro(SearchCompactness, bool);
  vtkGetMacro(SearchCompactness, bool);
  vtkBooleanMacro(SearchCompactness, bool);
  ///@}

  ///@{
  /// Rounds of labeling repairs at most. Range [0, 1000]; default 20.
  vtkSetMacro(RepairRounds, int);
  vtkGetMacro(RepairRounds, int);
  static double GetRepairRoundsMinValue();
  static double GetRepairRoundsMaxValue();
  ///@}

  ///@{
  /// On (default): an input whose cells are all within AngleTolerance of an axis is a polycube already and
  /// passes through unchanged (both ports; field data InputWasPolycube 1), so the map can stand in front of
  /// any chain. Off: every input is mapped.
  vtkSetMacro(PassPolycubes, bool);
  vtkGetMacro(PassPolycubes, bool);
  vtkBooleanMacro(PassPolycubes, bool);
  ///@}

  ///@{
  /// The angle (degrees) within which a cell normal counts as on its axis, for PassPolycubes; as
  /// vtkPolycubeExtract's AngleTolerance. Range (0, 45); default 5.
  vtkSetMacro(AngleTolerance, double);
  vtkGetMacro(AngleTolerance, double);
  static double GetAngleToleranceMinValue();
  static double GetAngleToleranceMaxValue();
  ///@}

protected:
  vtkPolycubeMap();
  ~vtkPolycubeMap() override = default;

  void Execute(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;
  std::string FailurePrefix(bool badInput) const override;

  // Defaults: the library's polycube::PolycubeMapOptions (set in the constructor).
  double Fidelity;
  double Compactness;
  int RepairRounds;
  bool SearchCompactness;
  bool PassPolycubes = true;
  double AngleTolerance;

private:
  vtkPolycubeMap(const vtkPolycubeMap&) = delete;
  void operator=(const vtkPolycubeMap&) = delete;
};

#endif
