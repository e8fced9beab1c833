#include "PolycubeStructure.h"

#include "Common/Error.h"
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
#include <cmath>

namespace
{
vtkIntArray* NewIntArray(vtkIdType tuples, int components, const char* name, int fill)
{
  vtkIntArray* a = vtkIntArray::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  a->Fill(fill);
  return a;
}

template <typename ArrayT>
ArrayT* Required(vtkFieldData* data, const char* name, const char* where)
{
  ArrayT* a = ArrayT::SafeDownCast(data->GetAbstractArray(name));
  if (!a)
  {
    throw polycube::InputError(polycube::Message("the input is not a polycube structure: its ", where,
      " array '", name, "' is missing (connect the first output of PolycubeExtract or a later filter)"));
  }
  return a;
}

std::vector<polycube::CandidatePair> ReadPairs(vtkPolyData* input)
{
  namespace A = PolycubeArrays;
  std::vector<polycube::CandidatePair> pairs;
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* elementType = cd->GetArray(A::ElementType);
  vtkDataArray* state = cd->GetArray(A::PairState);
  vtkDataArray* axis = cd->GetArray(A::PairAxis);
  vtkDataArray* delta = cd->GetArray(A::PairDelta);
  vtkDataArray* aligned = cd->GetArray(A::PairAlignedAxes);
  if (!elementType || !state || !axis || !delta || !aligned)
    return pairs;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
  {
    if (static_cast<int>(elementType->GetComponent(cell, 0)) != PolycubeElementTypes::Pair)
      continue;
    input->GetCellPoints(cell, ids);
    if (ids->GetNumberOfIds() != 2)
      throw polycube::InputError(polycube::Message("pair cell ", cell, " does not have two points"));
    polycube::CandidatePair p;
    p.a = static_cast<int>(ids->GetId(0));
    p.b = static_cast<int>(ids->GetId(1));
    p.state = static_cast<polycube::PairState>(static_cast<int>(state->GetComponent(cell, 0)));
    p.axis = static_cast<int>(axis->GetComponent(cell, 0));
    p.delta = delta->GetComponent(cell, 0);
    p.alignedAxes = static_cast<int>(aligned->GetComponent(cell, 0));
    pairs.push_back(p);
  }
  return pairs;
}

std::vector<polycube::DummyVertex> ReadDummies(vtkPolyData* input)
{
  namespace A = PolycubeArrays;
  std::vector<polycube::DummyVertex> dummies;
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* elementType = cd->GetArray(A::ElementType);
  vtkDataArray* axis = cd->GetArray(A::DummyAxis);
  vtkDataArray* sign = cd->GetArray(A::DummySign);
  vtkDataArray* face = cd->GetArray(A::DummyFace);
  vtkDataArray* onEdge = cd->GetArray(A::DummyOnEdge);
  vtkDataArray* source = cd->GetArray(A::DummySourceEdge);
  vtkDataArray* gridCoords = input->GetPointData()->GetArray(A::GridCoordinates);
  if (!elementType || !axis || !sign || !face || !onEdge || !source || !gridCoords)
    return dummies;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
  {
    if (static_cast<int>(elementType->GetComponent(cell, 0)) != PolycubeElementTypes::DummyEdge)
      continue;
    input->GetCellPoints(cell, ids);
    if (ids->GetNumberOfIds() != 2)
      throw polycube::InputError(polycube::Message("dummy edge cell ", cell, " does not have two points"));
    polycube::DummyVertex d;
    d.corner = static_cast<int>(ids->GetId(0));
    gridCoords->GetTuple(ids->GetId(1), d.position.data());
    d.axis = static_cast<int>(axis->GetComponent(cell, 0));
    d.sign = static_cast<int>(sign->GetComponent(cell, 0));
    d.face = static_cast<int>(face->GetComponent(cell, 0));
    d.onEdge = static_cast<int>(onEdge->GetComponent(cell, 0));
    d.edge = static_cast<int>(source->GetComponent(cell, 0));
    polycube::Vec3 c;
    gridCoords->GetTuple(ids->GetId(0), c.data());
    d.length = std::abs(d.position[d.axis] - c[d.axis]);
    dummies.push_back(d);
  }
  return dummies;
}

std::vector<polycube::PlaneGuard> ReadGuards(vtkPolyData* input, int faces)
{
  namespace A = PolycubeArrays;
  std::vector<polycube::PlaneGuard> guards;
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* elementType = cd->GetArray(A::ElementType);
  vtkDataArray* axis = cd->GetArray(A::GuardAxis);
  vtkDataArray* onFaces = cd->GetArray(A::GuardFaces);
  vtkDataArray* gridCoords = input->GetPointData()->GetArray(A::GridCoordinates);
  if (!elementType || !axis || !onFaces || !gridCoords)
    return guards;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
  {
    if (static_cast<int>(elementType->GetComponent(cell, 0)) != PolycubeElementTypes::PlaneGuard)
      continue;
    input->GetCellPoints(cell, ids);
    polycube::PlaneGuard g;
    g.axis = static_cast<int>(axis->GetComponent(cell, 0));
    g.faces[0] = static_cast<int>(onFaces->GetComponent(cell, 0));
    g.faces[1] = static_cast<int>(onFaces->GetComponent(cell, 1));
    if (ids->GetNumberOfIds() != 2 || g.axis < 0 || g.axis > 2 || g.faces[0] < 0 || g.faces[1] < 0 ||
      g.faces[0] >= faces || g.faces[1] >= faces)
      throw polycube::InputError(polycube::Message("plane guard cell ", cell, " is malformed"));
    gridCoords->GetTuple(ids->GetId(0), g.point.data());
    guards.push_back(g);
  }
  return guards;
}

std::vector<std::string> ReadWarnings(vtkPolyData* input)
{
  std::vector<std::string> warnings;
  vtkStringArray* w = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray(PolycubeArrays::Warnings));
  if (w)
    for (vtkIdType i = 0; i < w->GetNumberOfValues(); ++i)
      warnings.push_back(w->GetValue(i));
  return warnings;
}
} // namespace

void PolycubeStructure::Write(vtkPolyData* output) const
{
  namespace A = PolycubeArrays;
  const polycube::Polycube& pc = this->cube;
  const polycube::GridMapping& grid = this->grid;
  const std::vector<polycube::Vec3>* inputGrid = this->inputGrid.empty() ? nullptr : &this->inputGrid;
  const std::vector<polycube::CandidatePair>* pairs = this->pairs.empty() ? nullptr : &this->pairs;
  const std::vector<polycube::DummyVertex>* dummies = this->dummies.empty() ? nullptr : &this->dummies;
  const std::vector<std::string>& warnings = this->warnings;
  const vtkIdType nCorners = static_cast<vtkIdType>(pc.corners.size());
  const vtkIdType nDummies = dummies ? static_cast<vtkIdType>(dummies->size()) : 0;
  const vtkIdType nGuards = static_cast<vtkIdType>(this->guards.size());
  const vtkIdType guardPoints = nCorners + nDummies; // two points per guard, one on each face
  const vtkIdType nPoints = nCorners + nDummies + 2 * nGuards;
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
  for (vtkIdType i = 0; i < nCorners; ++i)
  {
    const auto& c = pc.corners[i];
    points->SetPoint(i, grid.ToWorld(c.position).data());
    gridCoords->SetTuple(i, c.position.data());
    inputCoords->SetTuple(i, inputGrid ? (*inputGrid)[i].data() : c.position.data());
    cornerId->SetValue(i, static_cast<int>(i));
    cornerType->SetValue(i, static_cast<int>(c.type));
    surfacePoint->SetValue(i, c.surfacePoint);
  }
  for (vtkIdType d = 0; d < nDummies; ++d)
  {
    const polycube::Vec3& p = (*dummies)[d].position;
    points->SetPoint(nCorners + d, grid.ToWorld(p).data());
    gridCoords->SetTuple(nCorners + d, p.data());
    inputCoords->SetTuple(nCorners + d, p.data());
    pointKind->SetValue(nCorners + d, 1);
  }
  for (vtkIdType g = 0; g < nGuards; ++g)
  {
    const polycube::PlaneGuard& guard = this->guards[g];
    polycube::Vec3 ends[2] = { guard.point, guard.point };
    ends[1][guard.axis] = pc.faces[guard.faces[1]].coordinate;
    for (int k = 0; k < 2; ++k)
    {
      points->SetPoint(guardPoints + 2 * g + k, grid.ToWorld(ends[k]).data());
      gridCoords->SetTuple(guardPoints + 2 * g + k, ends[k].data());
      inputCoords->SetTuple(guardPoints + 2 * g + k, ends[k].data());
      pointKind->SetValue(guardPoints + 2 * g + k, 2);
    }
  }
  output->SetPoints(points);
  vtkPointData* pd = output->GetPointData();
  pd->Initialize();
  pd->AddArray(cornerId);
  pd->AddArray(cornerType);
  pd->AddArray(gridCoords);
  pd->AddArray(inputCoords);
  pd->AddArray(surfacePoint);
  pd->AddArray(pointKind);
  for (vtkIntArray* a : { cornerId, cornerType, surfacePoint, pointKind })
    a->Delete();

  // Lines first (edges, pairs, dummy edges), then polygons (loops): VTK numbers cells that way.
  vtkNew<vtkCellArray> lines, polys;
  vtkIdType nLoops = 0;
  for (const auto& f : pc.faces)
    nLoops += static_cast<vtkIdType>(f.loops.size());
  const vtkIdType nEdges = static_cast<vtkIdType>(pc.edges.size());
  const vtkIdType nPairs = pairs ? static_cast<vtkIdType>(pairs->size()) : 0;
  const vtkIdType nCells = nEdges + nPairs + nDummies + nGuards + nLoops;
  vtkIntArray* elementType = NewIntArray(nCells, 1, A::ElementType, 0);
  vtkIntArray* edgeAxis = NewIntArray(nCells, 1, A::EdgeAxis, -1);
  vtkIntArray* edgeFaces = NewIntArray(nCells, 2, A::EdgeFaces, -1);
  vtkIntArray* edgeConvex = NewIntArray(nCells, 1, A::EdgeConvex, -1);
  vtkIntArray* faceId = NewIntArray(nCells, 1, A::FaceId, -1);
  vtkIntArray* faceLabel = NewIntArray(nCells, 1, A::FaceLabel, -1);
  vtkIntArray* loopRole = NewIntArray(nCells, 1, A::LoopRole, -1);
  vtkIntArray* pairState = NewIntArray(nCells, 1, A::PairState, -1);
  vtkIntArray* pairAxis = NewIntArray(nCells, 1, A::PairAxis, -1);
  vtkIntArray* pairAligned = NewIntArray(nCells, 1, A::PairAlignedAxes, 0);
  vtkIntArray* dummyAxis = NewIntArray(nCells, 1, A::DummyAxis, -1);
  vtkIntArray* dummySign = NewIntArray(nCells, 1, A::DummySign, 0);
  vtkIntArray* dummyFace = NewIntArray(nCells, 1, A::DummyFace, -1);
  vtkIntArray* dummyOnEdge = NewIntArray(nCells, 1, A::DummyOnEdge, -1);
  vtkIntArray* dummySource = NewIntArray(nCells, 1, A::DummySourceEdge, -1);
  vtkIntArray* guardAxis = NewIntArray(nCells, 1, A::GuardAxis, -1);
  vtkIntArray* guardFaces = NewIntArray(nCells, 2, A::GuardFaces, -1);
  vtkNew<vtkDoubleArray> pairDelta;
  pairDelta->SetName(A::PairDelta);
  pairDelta->SetNumberOfTuples(nCells);
  pairDelta->Fill(0.0);
  vtkNew<vtkUnsignedCharArray> color;
  color->SetName(A::ThesisColor);
  color->SetNumberOfComponents(3);
  color->SetNumberOfTuples(nCells);
  auto setColor = [&](vtkIdType cell, unsigned char r, unsigned char g, unsigned char b) {
    const unsigned char rgb[3] = { r, g, b };
    color->SetTypedTuple(cell, rgb);
  };
  vtkIdType cell = 0;
  for (vtkIdType e = 0; e < nEdges; ++e, ++cell)
  {
    const auto& edge = pc.edges[e];
    const vtkIdType ends[2] = { edge.corners[0], edge.corners[1] };
    lines->InsertNextCell(2, ends);
    elementType->SetValue(cell, PolycubeElementTypes::Edge);
    edgeAxis->SetValue(cell, edge.axis);
    edgeFaces->SetTypedComponent(cell, 0, edge.faces[0]);
    edgeFaces->SetTypedComponent(cell, 1, edge.faces[1]);
    edgeConvex->SetValue(cell, edge.convex ? 1 : 0);
    setColor(cell, 128, 128, 128);
  }
  for (vtkIdType p = 0; p < nPairs; ++p, ++cell)
  {
    const auto& pair = (*pairs)[p];
    const vtkIdType ends[2] = { pair.a, pair.b };
    lines->InsertNextCell(2, ends);
    elementType->SetValue(cell, PolycubeElementTypes::Pair);
    pairState->SetValue(cell, static_cast<int>(pair.state));
    pairAxis->SetValue(cell, pair.axis);
    pairDelta->SetValue(cell, pair.delta);
    pairAligned->SetValue(cell, pair.alignedAxes);
    // thesis figure 5.5: x red, y blue, z green, ignored or already aligned orange
    if (pair.state == polycube::PairState::Attract && pair.axis == 0)
      setColor(cell, 220, 30, 30);
    else if (pair.state == polycube::PairState::Attract && pair.axis == 1)
      setColor(cell, 30, 60, 230);
    else if (pair.state == polycube::PairState::Attract && pair.axis == 2)
      setColor(cell, 30, 170, 50);
    else
      setColor(cell, 255, 140, 0);
  }
  for (vtkIdType d = 0; d < nDummies; ++d, ++cell)
  {
    const auto& dummy = (*dummies)[d];
    const vtkIdType ends[2] = { dummy.corner, nCorners + d };
    lines->InsertNextCell(2, ends);
    elementType->SetValue(cell, PolycubeElementTypes::DummyEdge);
    dummyAxis->SetValue(cell, dummy.axis);
    dummySign->SetValue(cell, dummy.sign);
    dummyFace->SetValue(cell, dummy.face);
    dummyOnEdge->SetValue(cell, dummy.onEdge);
    dummySource->SetValue(cell, dummy.edge);
    setColor(cell, 0, 0, 0);
  }
  for (vtkIdType g = 0; g < nGuards; ++g, ++cell)
  {
    const vtkIdType ends[2] = { guardPoints + 2 * g, guardPoints + 2 * g + 1 };
    lines->InsertNextCell(2, ends);
    elementType->SetValue(cell, PolycubeElementTypes::PlaneGuard);
    guardAxis->SetValue(cell, this->guards[g].axis);
    guardFaces->SetTypedComponent(cell, 0, this->guards[g].faces[0]);
    guardFaces->SetTypedComponent(cell, 1, this->guards[g].faces[1]);
    setColor(cell, 140, 0, 140);
  }
  vtkNew<vtkDoubleArray> faceCoordinates;
  faceCoordinates->SetName(A::FaceCoordinates);
  vtkNew<vtkIntArray> faceLabels;
  faceLabels->SetName(A::FaceLabels);
  for (size_t f = 0; f < pc.faces.size(); ++f)
  {
    const auto& face = pc.faces[f];
    const int axis = polycube::LabelAxis(face.label);
    faceCoordinates->InsertNextValue(grid.ToWorld(axis, face.coordinate));
    faceLabels->InsertNextValue(face.label);
    for (size_t l = 0; l < face.loops.size(); ++l, ++cell)
    {
      polys->InsertNextCell(static_cast<vtkIdType>(face.loops[l].size()));
      for (int c : face.loops[l])
        polys->InsertCellPoint(c);
      elementType->SetValue(cell, PolycubeElementTypes::FaceLoop);
      faceId->SetValue(cell, static_cast<int>(f));
      faceLabel->SetValue(cell, face.label);
      loopRole->SetValue(cell, l == 0 ? 0 : 1);
      setColor(cell, 210, 210, 210);
    }
  }
  output->SetLines(lines);
  output->SetPolys(polys);
  vtkCellData* cd = output->GetCellData();
  cd->Initialize();
  for (vtkIntArray* a : { elementType, edgeAxis, edgeFaces, edgeConvex, faceId, faceLabel, loopRole, pairState, pairAxis,
         pairAligned, dummyAxis, dummySign, dummyFace, dummyOnEdge, dummySource, guardAxis, guardFaces })
  {
    cd->AddArray(a);
    a->Delete();
  }
  cd->AddArray(pairDelta);
  cd->AddArray(color);
  cd->SetActiveScalars(A::ThesisColor); // what to colour by (direct RGB: the thesis's colours)

  vtkFieldData* fd = output->GetFieldData();
  fd->Initialize();
  vtkNew<vtkDoubleArray> origin;
  origin->SetName(A::GridOrigin);
  origin->SetNumberOfComponents(3);
  origin->InsertNextTuple(grid.origin.data());
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName(A::GridSpacing);
  spacing->InsertNextValue(grid.spacing);
  vtkNew<vtkIntArray> genus;
  genus->SetName(A::Genus);
  genus->InsertNextValue(pc.genus);
  vtkNew<vtkStringArray> messages;
  messages->SetName(A::Warnings);
  for (const auto& w : warnings)
    messages->InsertNextValue(w);
  fd->AddArray(origin);
  fd->AddArray(spacing);
  fd->AddArray(genus);
  fd->AddArray(faceCoordinates);
  fd->AddArray(faceLabels);
  fd->AddArray(messages);
}

void PolycubeStructure::Read(vtkPolyData* input)
{
  namespace A = PolycubeArrays;
  polycube::Polycube& pc = this->cube;
  polycube::GridMapping& grid = this->grid;
  std::vector<polycube::Vec3>* inputGrid = &this->inputGrid;
  if (!input || input->GetNumberOfPoints() == 0)
    throw polycube::InputError("the input polycube structure is empty (did the previous filter fail?)");
  vtkFieldData* fd = input->GetFieldData();
  vtkDataArray* origin = Required<vtkDataArray>(fd, A::GridOrigin, "field");
  vtkDataArray* spacing = Required<vtkDataArray>(fd, A::GridSpacing, "field");
  vtkDataArray* labels = Required<vtkDataArray>(fd, A::FaceLabels, "field");
  vtkDataArray* genus = Required<vtkDataArray>(fd, A::Genus, "field");
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* gridCoords = Required<vtkDataArray>(pd, A::GridCoordinates, "point");
  vtkDataArray* inputCoords = Required<vtkDataArray>(pd, A::InputGridCoordinates, "point");
  vtkDataArray* cornerType = Required<vtkDataArray>(pd, A::CornerType, "point");
  vtkDataArray* surfacePoint = pd->GetArray(A::SurfacePointId);
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* elementType = Required<vtkDataArray>(cd, A::ElementType, "cell");
  vtkDataArray* edgeAxis = Required<vtkDataArray>(cd, A::EdgeAxis, "cell");
  vtkDataArray* edgeFaces = Required<vtkDataArray>(cd, A::EdgeFaces, "cell");
  vtkDataArray* edgeConvex = Required<vtkDataArray>(cd, A::EdgeConvex, "cell");
  vtkDataArray* faceId = Required<vtkDataArray>(cd, A::FaceId, "cell");
  vtkDataArray* loopRole = Required<vtkDataArray>(cd, A::LoopRole, "cell");

  grid.origin = { origin->GetComponent(0, 0), origin->GetComponent(0, 1), origin->GetComponent(0, 2) };
  grid.spacing = spacing->GetComponent(0, 0);
  if (!(grid.spacing > 0))
    throw polycube::InputError("the input's GridSpacing is not positive");
  pc = polycube::Polycube();
  pc.genus = static_cast<int>(genus->GetComponent(0, 0));
  // Corners come first; dummy vertices (PointKind 1), if any, after them.
  vtkDataArray* pointKind = pd->GetArray(A::PointKind);
  vtkIdType nCorners = input->GetNumberOfPoints();
  if (pointKind)
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
      if (pointKind->GetComponent(i, 0) != 0)
      {
        nCorners = i;
        break;
      }
  pc.corners.resize(nCorners);
  if (inputGrid)
    inputGrid->resize(nCorners);
  for (vtkIdType i = 0; i < nCorners; ++i)
  {
    auto& c = pc.corners[i];
    gridCoords->GetTuple(i, c.position.data());
    if (inputGrid)
      inputCoords->GetTuple(i, (*inputGrid)[i].data());
    c.type = static_cast<polycube::CornerType>(static_cast<int>(cornerType->GetComponent(i, 0)));
    c.surfacePoint = surfacePoint ? static_cast<int>(surfacePoint->GetComponent(i, 0)) : -1;
  }
  const vtkIdType nFaces = labels->GetNumberOfTuples();
  pc.faces.resize(nFaces);
  for (vtkIdType f = 0; f < nFaces; ++f)
  {
    pc.faces[f].label = static_cast<int>(labels->GetComponent(f, 0)); // its plane: from its corners (below)
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
  {
    const int type = static_cast<int>(elementType->GetComponent(cell, 0));
    if (type != PolycubeElementTypes::Edge && type != PolycubeElementTypes::FaceLoop)
      continue;
    input->GetCellPoints(cell, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      if (ids->GetId(k) < 0 || ids->GetId(k) >= nCorners)
        throw polycube::InputError(polycube::Message("cell ", cell, " refers to a point that is not a corner"));
    if (type == PolycubeElementTypes::Edge)
    {
      if (ids->GetNumberOfIds() != 2)
        throw polycube::InputError(polycube::Message("edge cell ", cell, " does not have two corners"));
      polycube::PolycubeEdge e;
      e.corners[0] = static_cast<int>(ids->GetId(0));
      e.corners[1] = static_cast<int>(ids->GetId(1));
      e.axis = static_cast<int>(edgeAxis->GetComponent(cell, 0));
      e.faces[0] = static_cast<int>(edgeFaces->GetComponent(cell, 0));
      e.faces[1] = static_cast<int>(edgeFaces->GetComponent(cell, 1));
      e.convex = edgeConvex->GetComponent(cell, 0) > 0;
      const int id = static_cast<int>(pc.edges.size());
      pc.corners[e.corners[0]].edges.push_back(id);
      pc.corners[e.corners[1]].edges.push_back(id);
      pc.edges.push_back(e);
    }
    else
    {
      const int f = static_cast<int>(faceId->GetComponent(cell, 0));
      if (f < 0 || f >= nFaces)
        throw polycube::InputError(polycube::Message("loop cell ", cell, " names face ", f, ", which does not exist"));
      std::vector<int> loop(ids->GetNumberOfIds());
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        loop[k] = static_cast<int>(ids->GetId(k));
      auto& loops = pc.faces[f].loops;
      if (loopRole->GetComponent(cell, 0) == 0)
        loops.insert(loops.begin(), std::move(loop));
      else
        loops.push_back(std::move(loop));
    }
  }
  for (vtkIdType f = 0; f < nFaces; ++f)
  {
    if (pc.faces[f].loops.empty())
      throw polycube::InputError(polycube::Message("face ", f, " has no loop cell in the input"));
    for (const auto& loop : pc.faces[f].loops)
      for (int c : loop)
      {
        auto& faces = pc.corners[c].faces;
        if (std::find(faces.begin(), faces.end(), static_cast<int>(f)) == faces.end())
          faces.push_back(static_cast<int>(f));
      }
  }
  // Each face's plane is its corners' (GridCoordinates, exact); FaceCoordinates is for reading only.
  for (vtkIdType f = 0; f < nFaces; ++f)
  {
    auto& face = pc.faces[f];
    const int axis = polycube::LabelAxis(face.label);
    face.coordinate = pc.corners[face.loops[0][0]].position[axis];
    for (const auto& loop : face.loops)
      for (int c : loop)
        if (pc.corners[c].position[axis] != face.coordinate)
          throw polycube::InputError(polycube::Message("face ", f, ": corner ", c, " is not on the face's plane (",
            polycube::AxisName(axis), " = ", pc.corners[c].position[axis], " instead of ", face.coordinate,
            " in GridCoordinates)"));
  }
  this->pairs = ReadPairs(input);
  this->guards = ReadGuards(input, static_cast<int>(nFaces));
  this->dummies = ReadDummies(input);
  this->warnings = ReadWarnings(input);
}
