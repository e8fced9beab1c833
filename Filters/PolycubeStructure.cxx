#include "PolycubeStructure.h"

#include "Common/Error.h"
#include "Layout/LayoutTransfer.h"
#include "PolycubeArrayNames.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace
{
namespace A = PolycubeArrays;
using polycube::InputError;
using polycube::Message;

vtkIntArray* NewIntArray(vtkIdType tuples, int components, const char* name, int fill)
{
  vtkIntArray* a = vtkIntArray::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  a->Fill(fill);
  return a;
}

// An array of the structure, checked before any value is read: a crafted file must not make the readers
// reach past an array's end. `tuples` is how many it must hold (its points, its cells, at least one field
// value); `components` how many it must have at least. Missing: InputError naming it, or nullptr when
// `required` is false.
vtkDataArray* StructureArray(vtkFieldData* data, const char* name, const char* where, vtkIdType tuples, int components,
  bool required = true)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(data->GetAbstractArray(name));
  if (!a)
  {
    if (!required)
      return nullptr;
    throw InputError(Message("the input is not a polycube structure: its ", where, " array '", name,
      "' is missing (connect the first output of PolycubeExtract or a later filter)"));
  }
  if (a->GetNumberOfComponents() < components || a->GetNumberOfTuples() < tuples)
    throw InputError(Message("the input's ", where, " array '", name, "' has ", a->GetNumberOfTuples(), " tuples of ",
      a->GetNumberOfComponents(), " components; the structure needs ", tuples, " of ", components));
  return a;
}

// An integer of an array, checked: a value outside [low, high] (or not an integer) is an InputError naming
// the array and the index.
int IntegerIn(vtkDataArray* a, vtkIdType index, int component, int low, int high)
{
  const double v = a->GetComponent(index, component);
  if (!(v >= low && v <= high) || v != std::floor(v))
    throw InputError(Message("the input's array '", a->GetName(), "' at index ", index, " holds ", v,
      ", outside ", low, "..", high));
  return static_cast<int>(v);
}

// The cells of one element type, in order, each with exactly `points` points that all lie in
// [0, pointLimit): visit(cell, ids). Any other cell of that type is an InputError naming it.
template <typename Visit>
void ForEachElement(vtkPolyData* input, vtkDataArray* elementType, int type, const char* what, vtkIdType points,
  vtkIdType pointLimit, Visit visit)
{
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
  {
    if (elementType->GetComponent(cell, 0) != type)
      continue;
    input->GetCellPoints(cell, ids);
    if (points > 0 && ids->GetNumberOfIds() != points)
      throw InputError(Message(what, " cell ", cell, " has ", ids->GetNumberOfIds(), " points instead of ", points));
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      if (ids->GetId(k) < 0 || ids->GetId(k) >= pointLimit)
        throw InputError(Message(what, " cell ", cell, " refers to point ", ids->GetId(k), ", which is not ",
          pointLimit == input->GetNumberOfPoints() ? "a point of the input" : "a corner"));
    visit(cell, ids.Get());
  }
}

// What the optional readers share: the structure's element types and its grid coordinates.
struct Elements
{
  vtkPolyData* input;
  vtkDataArray* elementType;
  vtkDataArray* gridCoords;
  vtkIdType corners;
  int faces, edges;

  vtkDataArray* Cells(const char* name, int components = 1) const
  {
    return StructureArray(this->input->GetCellData(), name, "cell", this->input->GetNumberOfCells(), components, false);
  }
};

std::vector<polycube::CandidatePair> ReadPairs(const Elements& e)
{
  std::vector<polycube::CandidatePair> pairs;
  vtkDataArray* state = e.Cells(A::PairState);
  vtkDataArray* axis = e.Cells(A::PairAxis);
  vtkDataArray* delta = e.Cells(A::PairDelta);
  vtkDataArray* aligned = e.Cells(A::PairAlignedAxes);
  if (!state || !axis || !delta || !aligned)
    return pairs;
  ForEachElement(e.input, e.elementType, PolycubeElementTypes::Pair, "pair", 2, e.corners,
    [&](vtkIdType cell, vtkIdList* ids) {
      polycube::CandidatePair p;
      p.a = static_cast<int>(ids->GetId(0));
      p.b = static_cast<int>(ids->GetId(1));
      p.state = static_cast<polycube::PairState>(
        IntegerIn(state, cell, 0, 0, static_cast<int>(polycube::PairState::DroppedExternal)));
      p.axis = IntegerIn(axis, cell, 0, -1, 2);
      p.delta = delta->GetComponent(cell, 0);
      p.alignedAxes = IntegerIn(aligned, cell, 0, 0, 7); // a bit per axis
      if (!std::isfinite(p.delta))
        throw InputError(Message("the input's array '", A::PairDelta, "' at index ", cell, " is not finite"));
      pairs.push_back(p);
    });
  return pairs;
}

std::vector<polycube::DummyVertex> ReadDummies(const Elements& e)
{
  std::vector<polycube::DummyVertex> dummies;
  vtkDataArray* axis = e.Cells(A::DummyAxis);
  vtkDataArray* sign = e.Cells(A::DummySign);
  vtkDataArray* face = e.Cells(A::DummyFace);
  vtkDataArray* onEdge = e.Cells(A::DummyOnEdge);
  vtkDataArray* source = e.Cells(A::DummySourceEdge);
  if (!axis || !sign || !face || !onEdge || !source)
    return dummies;
  const vtkIdType points = e.input->GetNumberOfPoints();
  ForEachElement(e.input, e.elementType, PolycubeElementTypes::DummyEdge, "dummy edge", 2, points,
    [&](vtkIdType cell, vtkIdList* ids) {
      polycube::DummyVertex d;
      d.corner = static_cast<int>(ids->GetId(0));
      if (d.corner >= e.corners)
        throw InputError(Message("dummy edge cell ", cell, " starts at point ", d.corner, ", which is not a corner"));
      e.gridCoords->GetTuple(ids->GetId(1), d.position.data());
      d.axis = IntegerIn(axis, cell, 0, 0, 2);
      d.sign = IntegerIn(sign, cell, 0, -1, 1);
      d.face = IntegerIn(face, cell, 0, 0, e.faces - 1);
      d.onEdge = IntegerIn(onEdge, cell, 0, -1, e.edges - 1);
      d.edge = IntegerIn(source, cell, 0, -1, e.edges - 1);
      polycube::Vec3 c;
      e.gridCoords->GetTuple(ids->GetId(0), c.data());
      d.length = std::abs(d.position[d.axis] - c[d.axis]);
      dummies.push_back(d);
    });
  return dummies;
}

std::vector<polycube::PlaneGuard> ReadGuards(const Elements& e)
{
  std::vector<polycube::PlaneGuard> guards;
  vtkDataArray* axis = e.Cells(A::GuardAxis);
  vtkDataArray* onFaces = e.Cells(A::GuardFaces, 2);
  if (!axis || !onFaces)
    return guards;
  ForEachElement(e.input, e.elementType, PolycubeElementTypes::PlaneGuard, "plane guard", 2,
    e.input->GetNumberOfPoints(), [&](vtkIdType cell, vtkIdList* ids) {
      polycube::PlaneGuard g;
      g.axis = IntegerIn(axis, cell, 0, 0, 2);
      g.faces[0] = IntegerIn(onFaces, cell, 0, 0, e.faces - 1);
      g.faces[1] = IntegerIn(onFaces, cell, 1, 0, e.faces - 1);
      e.gridCoords->GetTuple(ids->GetId(0), g.point.data());
      guards.push_back(g);
    });
  return guards;
}

std::vector<std::string> ReadWarnings(vtkPolyData* input)
{
  std::vector<std::string> warnings;
  vtkStringArray* w = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray(A::Warnings));
  if (w)
    for (vtkIdType i = 0; i < w->GetNumberOfValues(); ++i)
      warnings.push_back(w->GetValue(i));
  return warnings;
}

// Thesis figure 5.5's colours: x red, y blue, z green, ignored or already aligned orange; edges grey, dummy
// edges black, guards purple, faces light grey.
using RGB = std::array<unsigned char, 3>;
RGB PairColor(const polycube::CandidatePair& pair)
{
  if (pair.state != polycube::PairState::Attract || pair.axis < 0 || pair.axis > 2)
    return { 255, 140, 0 };
  const RGB byAxis[3] = { { 220, 30, 30 }, { 30, 60, 230 }, { 30, 170, 50 } };
  return byAxis[pair.axis];
}

// The points: corners, dummy vertices (PointKind 1), two points per plane guard (PointKind 2).
void WritePoints(const PolycubeStructure& s, vtkPolyData* output)
{
  const polycube::Polycube& pc = s.cube;
  const vtkIdType nCorners = static_cast<vtkIdType>(pc.corners.size());
  const vtkIdType nDummies = static_cast<vtkIdType>(s.dummies.size());
  const vtkIdType guardPoints = nCorners + nDummies;
  const vtkIdType nPoints = guardPoints + 2 * static_cast<vtkIdType>(s.guards.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nPoints);
  vtkNew<vtkDoubleArray> gridCoords, inputCoords;
  gridCoords->SetName(A::GridCoordinates);
  inputCoords->SetName(A::InputGridCoordinates);
  for (auto* a : { gridCoords.Get(), inputCoords.Get() })
  {
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(nPoints);
  }
  vtkIntArray* cornerId = NewIntArray(nPoints, 1, A::CornerId, -1);
  vtkIntArray* cornerType = NewIntArray(nPoints, 1, A::CornerType, -1);
  vtkIntArray* surfacePoint = NewIntArray(nPoints, 1, A::SurfacePointId, -1);
  vtkIntArray* pointKind = NewIntArray(nPoints, 1, A::PointKind, 0);
  auto set = [&](vtkIdType i, const polycube::Vec3& p, const polycube::Vec3& input, int kind) {
    points->SetPoint(i, s.grid.ToWorld(p).data());
    gridCoords->SetTuple(i, p.data());
    inputCoords->SetTuple(i, input.data());
    pointKind->SetValue(i, kind);
  };
  for (vtkIdType i = 0; i < nCorners; ++i)
  {
    const auto& c = pc.corners[i];
    set(i, c.position, s.inputGrid.empty() ? c.position : s.inputGrid[i], 0);
    cornerId->SetValue(i, static_cast<int>(i));
    cornerType->SetValue(i, static_cast<int>(c.type));
    surfacePoint->SetValue(i, c.surfacePoint);
  }
  for (vtkIdType d = 0; d < nDummies; ++d)
    set(nCorners + d, s.dummies[d].position, s.dummies[d].position, 1);
  for (size_t g = 0; g < s.guards.size(); ++g)
  {
    const polycube::PlaneGuard& guard = s.guards[g];
    polycube::Vec3 far = guard.point;
    far[guard.axis] = pc.faces[guard.faces[1]].coordinate;
    set(guardPoints + 2 * static_cast<vtkIdType>(g), guard.point, guard.point, 2);
    set(guardPoints + 2 * static_cast<vtkIdType>(g) + 1, far, far, 2);
  }
  output->SetPoints(points);
  vtkPointData* pd = output->GetPointData();
  pd->Initialize();
  for (vtkIntArray* a : { cornerId, cornerType })
    pd->AddArray(a);
  pd->AddArray(gridCoords);
  pd->AddArray(inputCoords);
  for (vtkIntArray* a : { surfacePoint, pointKind })
    pd->AddArray(a);
  for (vtkIntArray* a : { cornerId, cornerType, surfacePoint, pointKind })
    a->Delete();
}

// The cell arrays, one value per cell of every element type (-1 or 0 where an array does not apply).
struct CellArrays
{
  std::vector<vtkIntArray*> ints;
  vtkIntArray *elementType, *edgeAxis, *edgeFaces, *edgeConvex, *faceId, *faceLabel, *loopRole, *pairState, *pairAxis,
    *pairAligned, *dummyAxis, *dummySign, *dummyFace, *dummyOnEdge, *dummySource, *guardAxis, *guardFaces;
  vtkNew<vtkDoubleArray> pairDelta;
  vtkNew<vtkUnsignedCharArray> color;

  explicit CellArrays(vtkIdType n)
  {
    auto make = [&](const char* name, int components, int fill) {
      this->ints.push_back(NewIntArray(n, components, name, fill));
      return this->ints.back();
    };
    elementType = make(A::ElementType, 1, 0);
    edgeAxis = make(A::EdgeAxis, 1, -1);
    edgeFaces = make(A::EdgeFaces, 2, -1);
    edgeConvex = make(A::EdgeConvex, 1, -1);
    faceId = make(A::FaceId, 1, -1);
    faceLabel = make(A::FaceLabel, 1, -1);
    loopRole = make(A::LoopRole, 1, -1);
    pairState = make(A::PairState, 1, -1);
    pairAxis = make(A::PairAxis, 1, -1);
    pairAligned = make(A::PairAlignedAxes, 1, 0);
    dummyAxis = make(A::DummyAxis, 1, -1);
    dummySign = make(A::DummySign, 1, 0);
    dummyFace = make(A::DummyFace, 1, -1);
    dummyOnEdge = make(A::DummyOnEdge, 1, -1);
    dummySource = make(A::DummySourceEdge, 1, -1);
    guardAxis = make(A::GuardAxis, 1, -1);
    guardFaces = make(A::GuardFaces, 2, -1);
    pairDelta->SetName(A::PairDelta);
    pairDelta->SetNumberOfTuples(n);
    pairDelta->Fill(0.0);
    color->SetName(A::ThesisColor);
    color->SetNumberOfComponents(3);
    color->SetNumberOfTuples(n);
  }
  void Set(vtkIdType cell, int type, const RGB& rgb)
  {
    this->elementType->SetValue(cell, type);
    this->color->SetTypedTuple(cell, rgb.data());
  }
  void MoveTo(vtkCellData* cd)
  {
    cd->Initialize();
    for (vtkIntArray* a : this->ints)
    {
      cd->AddArray(a);
      a->Delete();
    }
    this->ints.clear();
    cd->AddArray(this->pairDelta);
    cd->AddArray(this->color);
    cd->SetActiveScalars(A::ThesisColor); // what to colour by (direct RGB: the thesis's colours)
  }
};

// Lines first (edges, pairs, dummy edges, guards), then polygons (face loops): VTK numbers cells that way.
void WriteCells(const PolycubeStructure& s, vtkPolyData* output)
{
  const polycube::Polycube& pc = s.cube;
  const vtkIdType nCorners = static_cast<vtkIdType>(pc.corners.size());
  const vtkIdType guardPoints = nCorners + static_cast<vtkIdType>(s.dummies.size());
  vtkIdType nLoops = 0;
  for (const auto& f : pc.faces)
    nLoops += static_cast<vtkIdType>(f.loops.size());
  CellArrays arrays(static_cast<vtkIdType>(pc.edges.size() + s.pairs.size() + s.dummies.size() + s.guards.size()) + nLoops);
  vtkNew<vtkCellArray> lines, polys;
  vtkIdType cell = 0;
  auto line = [&](vtkIdType a, vtkIdType b) {
    const vtkIdType ends[2] = { a, b };
    lines->InsertNextCell(2, ends);
  };
  for (const auto& edge : pc.edges)
  {
    line(edge.corners[0], edge.corners[1]);
    arrays.Set(cell, PolycubeElementTypes::Edge, { 128, 128, 128 });
    arrays.edgeAxis->SetValue(cell, edge.axis);
    arrays.edgeFaces->SetTypedComponent(cell, 0, edge.faces[0]);
    arrays.edgeFaces->SetTypedComponent(cell, 1, edge.faces[1]);
    arrays.edgeConvex->SetValue(cell++, edge.convex ? 1 : 0);
  }
  for (const auto& pair : s.pairs)
  {
    line(pair.a, pair.b);
    arrays.Set(cell, PolycubeElementTypes::Pair, PairColor(pair));
    arrays.pairState->SetValue(cell, static_cast<int>(pair.state));
    arrays.pairAxis->SetValue(cell, pair.axis);
    arrays.pairDelta->SetValue(cell, pair.delta);
    arrays.pairAligned->SetValue(cell++, pair.alignedAxes);
  }
  for (size_t d = 0; d < s.dummies.size(); ++d)
  {
    const auto& dummy = s.dummies[d];
    line(dummy.corner, nCorners + static_cast<vtkIdType>(d));
    arrays.Set(cell, PolycubeElementTypes::DummyEdge, { 0, 0, 0 });
    arrays.dummyAxis->SetValue(cell, dummy.axis);
    arrays.dummySign->SetValue(cell, dummy.sign);
    arrays.dummyFace->SetValue(cell, dummy.face);
    arrays.dummyOnEdge->SetValue(cell, dummy.onEdge);
    arrays.dummySource->SetValue(cell++, dummy.edge);
  }
  for (size_t g = 0; g < s.guards.size(); ++g)
  {
    line(guardPoints + 2 * static_cast<vtkIdType>(g), guardPoints + 2 * static_cast<vtkIdType>(g) + 1);
    arrays.Set(cell, PolycubeElementTypes::PlaneGuard, { 140, 0, 140 });
    arrays.guardAxis->SetValue(cell, s.guards[g].axis);
    arrays.guardFaces->SetTypedComponent(cell, 0, s.guards[g].faces[0]);
    arrays.guardFaces->SetTypedComponent(cell++, 1, s.guards[g].faces[1]);
  }
  for (size_t f = 0; f < pc.faces.size(); ++f)
    for (size_t l = 0; l < pc.faces[f].loops.size(); ++l)
    {
      const auto& loop = pc.faces[f].loops[l];
      polys->InsertNextCell(static_cast<vtkIdType>(loop.size()));
      for (int c : loop)
        polys->InsertCellPoint(c);
      arrays.Set(cell, PolycubeElementTypes::FaceLoop, { 210, 210, 210 });
      arrays.faceId->SetValue(cell, static_cast<int>(f));
      arrays.faceLabel->SetValue(cell, pc.faces[f].label);
      arrays.loopRole->SetValue(cell++, l == 0 ? 0 : 1);
    }
  output->SetLines(lines);
  output->SetPolys(polys);
  arrays.MoveTo(output->GetCellData());
}

// The field data: the grid, the genus, the faces' planes (world) and labels, the warnings.
void WriteFields(const PolycubeStructure& s, vtkPolyData* output)
{
  vtkFieldData* fd = output->GetFieldData();
  fd->Initialize();
  vtkNew<vtkDoubleArray> origin, spacing, faceCoordinates;
  vtkNew<vtkIntArray> genus, faceLabels;
  vtkNew<vtkStringArray> messages;
  origin->SetName(A::GridOrigin);
  origin->SetNumberOfComponents(3);
  origin->InsertNextTuple(s.grid.origin.data());
  spacing->SetName(A::GridSpacing);
  spacing->InsertNextValue(s.grid.spacing);
  genus->SetName(A::Genus);
  genus->InsertNextValue(s.cube.genus);
  faceCoordinates->SetName(A::FaceCoordinates);
  faceLabels->SetName(A::FaceLabels);
  for (const auto& face : s.cube.faces)
  {
    faceCoordinates->InsertNextValue(s.grid.ToWorld(polycube::LabelAxis(face.label), face.coordinate));
    faceLabels->InsertNextValue(face.label);
  }
  messages->SetName(A::Warnings);
  for (const auto& w : s.warnings)
    messages->InsertNextValue(w);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ origin, spacing, genus, faceCoordinates,
         faceLabels, messages })
    fd->AddArray(a);
}

// The corners (up to the first non-corner point), their edges and the faces' loops.
void ReadCornersEdgesFaces(vtkPolyData* input, polycube::Polycube& pc, std::vector<polycube::Vec3>& inputGrid)
{
  vtkFieldData* fd = input->GetFieldData();
  vtkPointData* pd = input->GetPointData();
  vtkCellData* cd = input->GetCellData();
  const vtkIdType points = input->GetNumberOfPoints(), cells = input->GetNumberOfCells();
  vtkDataArray* labels = StructureArray(fd, A::FaceLabels, "field", 1, 1);
  vtkDataArray* genus = StructureArray(fd, A::Genus, "field", 1, 1);
  vtkDataArray* gridCoords = StructureArray(pd, A::GridCoordinates, "point", points, 3);
  vtkDataArray* inputCoords = StructureArray(pd, A::InputGridCoordinates, "point", points, 3);
  vtkDataArray* cornerType = StructureArray(pd, A::CornerType, "point", points, 1);
  vtkDataArray* surfacePoint = StructureArray(pd, A::SurfacePointId, "point", points, 1, false);
  vtkDataArray* pointKind = StructureArray(pd, A::PointKind, "point", points, 1, false);
  vtkDataArray* elementType = StructureArray(cd, A::ElementType, "cell", cells, 1);
  vtkDataArray* edgeAxis = StructureArray(cd, A::EdgeAxis, "cell", cells, 1);
  vtkDataArray* edgeFaces = StructureArray(cd, A::EdgeFaces, "cell", cells, 2);
  vtkDataArray* edgeConvex = StructureArray(cd, A::EdgeConvex, "cell", cells, 1);
  vtkDataArray* faceId = StructureArray(cd, A::FaceId, "cell", cells, 1);
  vtkDataArray* loopRole = StructureArray(cd, A::LoopRole, "cell", cells, 1);

  pc = polycube::Polycube();
  pc.genus = IntegerIn(genus, 0, 0, 0, std::numeric_limits<int>::max());
  // Corners come first; dummy vertices and guard points (PointKind 1, 2), if any, after them.
  vtkIdType nCorners = points;
  for (vtkIdType i = 0; pointKind && i < points; ++i)
    if (pointKind->GetComponent(i, 0) != 0)
    {
      nCorners = i;
      break;
    }
  for (vtkIdType i = 0; i < points; ++i)
  {
    double p[3];
    gridCoords->GetTuple(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(Message("the input's array '", A::GridCoordinates, "' at index ", i, " is not finite"));
  }
  pc.corners.resize(nCorners);
  inputGrid.resize(nCorners);
  for (vtkIdType i = 0; i < nCorners; ++i)
  {
    auto& c = pc.corners[i];
    gridCoords->GetTuple(i, c.position.data());
    inputCoords->GetTuple(i, inputGrid[i].data());
    c.type = static_cast<polycube::CornerType>(
      IntegerIn(cornerType, i, 0, 0, static_cast<int>(polycube::CornerType::OneConvexTwoConcave)));
    c.surfacePoint = surfacePoint ? IntegerIn(surfacePoint, i, 0, -1, std::numeric_limits<int>::max()) : -1;
  }
  const int nFaces = static_cast<int>(labels->GetNumberOfTuples());
  pc.faces.resize(nFaces);
  for (int f = 0; f < nFaces; ++f)
    pc.faces[f].label = IntegerIn(labels, f, 0, 0, 5); // its plane: from its corners (below)
  ForEachElement(input, elementType, PolycubeElementTypes::Edge, "edge", 2, nCorners,
    [&](vtkIdType cell, vtkIdList* ids) {
      polycube::PolycubeEdge e;
      e.corners[0] = static_cast<int>(ids->GetId(0));
      e.corners[1] = static_cast<int>(ids->GetId(1));
      e.axis = IntegerIn(edgeAxis, cell, 0, 0, 2);
      e.faces[0] = IntegerIn(edgeFaces, cell, 0, 0, nFaces - 1);
      e.faces[1] = IntegerIn(edgeFaces, cell, 1, 0, nFaces - 1);
      e.convex = edgeConvex->GetComponent(cell, 0) > 0;
      const int id = static_cast<int>(pc.edges.size());
      pc.corners[e.corners[0]].edges.push_back(id);
      pc.corners[e.corners[1]].edges.push_back(id);
      pc.edges.push_back(e);
    });
  ForEachElement(input, elementType, PolycubeElementTypes::FaceLoop, "loop", 0, nCorners,
    [&](vtkIdType cell, vtkIdList* ids) {
      const int f = IntegerIn(faceId, cell, 0, 0, nFaces - 1);
      std::vector<int> loop(ids->GetNumberOfIds());
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        loop[k] = static_cast<int>(ids->GetId(k));
      if (loop.size() < 3)
        throw InputError(Message("loop cell ", cell, " has ", loop.size(), " points (a loop has at least 3)"));
      auto& loops = pc.faces[f].loops;
      if (loopRole->GetComponent(cell, 0) == 0)
        loops.insert(loops.begin(), std::move(loop));
      else
        loops.push_back(std::move(loop));
    });
  for (int f = 0; f < nFaces; ++f)
  {
    auto& face = pc.faces[f];
    if (face.loops.empty())
      throw InputError(Message("face ", f, " has no loop cell in the input"));
    // Each face's plane is its corners' (GridCoordinates, exact); FaceCoordinates is for reading only.
    const int axis = polycube::LabelAxis(face.label);
    face.coordinate = pc.corners[face.loops[0][0]].position[axis];
    for (const auto& loop : face.loops)
      for (int c : loop)
      {
        auto& faces = pc.corners[c].faces;
        if (std::find(faces.begin(), faces.end(), f) == faces.end())
          faces.push_back(f);
        if (pc.corners[c].position[axis] != face.coordinate)
          throw InputError(Message("face ", f, ": corner ", c, " is not on the face's plane (",
            polycube::AxisName(axis), " = ", pc.corners[c].position[axis], " instead of ", face.coordinate,
            " in GridCoordinates)"));
      }
  }
}
} // namespace

void PolycubeStructure::Write(vtkPolyData* output) const
{
  WritePoints(*this, output);
  WriteCells(*this, output);
  WriteFields(*this, output);
}

void PolycubeStructure::Read(vtkPolyData* input)
{
  if (!input || input->GetNumberOfPoints() == 0)
    throw InputError("the input polycube structure is empty (did the previous filter fail?)");
  vtkFieldData* fd = input->GetFieldData();
  vtkDataArray* origin = StructureArray(fd, A::GridOrigin, "field", 1, 3);
  vtkDataArray* spacing = StructureArray(fd, A::GridSpacing, "field", 1, 1);
  this->grid.origin = { origin->GetComponent(0, 0), origin->GetComponent(0, 1), origin->GetComponent(0, 2) };
  this->grid.spacing = spacing->GetComponent(0, 0);
  if (!(this->grid.spacing > 0) || !std::isfinite(this->grid.spacing) || !std::isfinite(this->grid.origin[0]) ||
    !std::isfinite(this->grid.origin[1]) || !std::isfinite(this->grid.origin[2]))
    throw InputError("the input's GridSpacing is not positive or its GridOrigin is not finite");
  ReadCornersEdgesFaces(input, this->cube, this->inputGrid);
  const Elements elements{ input,
    StructureArray(input->GetCellData(), A::ElementType, "cell", input->GetNumberOfCells(), 1),
    StructureArray(input->GetPointData(), A::GridCoordinates, "point", input->GetNumberOfPoints(), 3),
    static_cast<vtkIdType>(this->cube.corners.size()), static_cast<int>(this->cube.faces.size()),
    static_cast<int>(this->cube.edges.size()) };
  this->pairs = ReadPairs(elements);
  this->guards = ReadGuards(elements);
  this->dummies = ReadDummies(elements);
  this->warnings = ReadWarnings(input);
}

std::vector<polycube::Vec3> InputPolycubePlaces(const PolycubeStructure& structure,
  const std::vector<polycube::Vec3>& gridPoints, const std::vector<int>& pointFace, int& unlocated)
{
  // The input polycube: the corners at their input positions.
  polycube::Polycube input = structure.cube;
  if (structure.inputGrid.size() == input.corners.size())
    for (size_t c = 0; c < input.corners.size(); ++c)
      input.corners[c].position = structure.inputGrid[c];
  for (auto& f : input.faces)
    f.coordinate = input.corners[f.loops[0][0]].position[polycube::LabelAxis(f.label)];
  bool moved = false; // straight from PolycubeExtract, the input polycube is this one
  for (size_t c = 0; c < input.corners.size(); ++c)
    moved = moved || input.corners[c].position != structure.cube.corners[c].position;
  std::vector<polycube::Vec3> places(gridPoints.size());
  unlocated = 0;
  if (!moved)
  {
    for (size_t p = 0; p < gridPoints.size(); ++p)
      places[p] = structure.grid.ToWorld(gridPoints[p]);
    return places;
  }
  const polycube::PolycubeDeformationMap map(structure.cube, input);
  for (size_t p = 0; p < gridPoints.size(); ++p)
    places[p] = structure.grid.ToWorld(pointFace[p] >= 0 ? map.ToInput(pointFace[p], gridPoints[p]) : gridPoints[p]);
  unlocated = map.Unlocated();
  return places;
}
