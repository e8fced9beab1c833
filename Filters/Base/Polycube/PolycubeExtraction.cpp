#include "Polycube/PolycubeExtraction.h"

#include "Common/Error.h"
#include "Common/UnionFind.h"
#include "Mesh/SelfIntersection.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace polycube
{

const char* CornerTypeName(CornerType type)
{
  switch (type)
  {
    case CornerType::ThreeConvex:
      return "three convex";
    case CornerType::ThreeConcave:
      return "three concave";
    case CornerType::TwoConvexOneConcave:
      return "two convex, one concave";
    case CornerType::OneConvexTwoConcave:
      return "one convex, two concave";
    default:
      return "other";
  }
}

namespace
{

constexpr double kPi = 3.14159265358979323846;

Vec3 AxisVector(int axis, double sign)
{
  Vec3 v{ 0, 0, 0 };
  v[axis] = sign;
  return v;
}

// Everything the extraction derives, with the ids of the cleaned surface; translated to input ids only
// in messages.
class Extractor
{
public:
  Extractor(const ExtractionOptions& options, ExtractionResult& result)
    : Options(options)
    , R(result)
    , Mesh(result.surface)
  {
  }

  void Run(const SurfaceMesh& input)
  {
    CheckParameter("AngleTolerance (degrees)", this->Options.angleToleranceDegrees,
      ExtractionRange::angleToleranceDegrees);
    CheckParameter("PlanarityTolerance", this->Options.planarityTolerance, ExtractionRange::planarityTolerance);
    CheckParameter("MergeTolerance", this->Options.mergeTolerance, ExtractionRange::mergeTolerance);
    this->Mesh = CleanSurface(input, this->Options.mergeTolerance, &this->R.clean);
    this->Adj = CheckClosedManifold(this->Mesh, &this->R.clean);
    const double volume = SignedVolume(this->Mesh);
    const Bounds bounds = ComputeBounds(this->Mesh.points);
    this->Diagonal = bounds.Diagonal();
    if (std::abs(volume) <= 1e-12 * std::pow(this->Diagonal, 3))
    {
      throw InputError("the surface encloses no volume (its signed volume is zero)");
    }
    if (volume < 0)
    {
      FlipOrientation(this->Mesh);
      this->Adj = CheckClosedManifold(this->Mesh, &this->R.clean);
      this->R.flippedOrientation = true;
      this->R.warnings.push_back("the surface's normals pointed inwards; it was reoriented outwards");
    }
    if (this->R.clean.mergedPoints > 0)
    {
      this->R.warnings.push_back(Message(this->R.clean.mergedPoints, " coincident points were merged"));
    }
    if (this->R.clean.droppedDegenerateCells > 0)
    {
      this->R.warnings.push_back(Message(this->R.clean.droppedDegenerateCells, " degenerate cells were dropped"));
    }
    const int chi = EulerCharacteristic(this->Mesh);
    if (chi % 2 != 0 || chi > 2)
    {
      throw InputError(Message("the surface has Euler characteristic ", chi, ", which no closed surface has"));
    }
    this->R.polycube.genus = (2 - chi) / 2;

    this->LabelCells();
    this->BuildFaces();
    this->BuildFans();
    this->FindCorners();
    this->TraceEdges();
    this->TraceLoops();
    this->ClassifyCorners();
    // Last, as it is the costliest check: every check above looks at cells one neighbourhood at a time, so
    // a surface that passes through itself (closed, manifold and axis-aligned, yet bounding no volume)
    // gets here.
    if (const auto hit = FindSelfIntersection(this->Mesh))
    {
      const Vec3 near = this->Mesh.points[this->Mesh.polygons[hit->first][0]];
      throw InputError(Message("the surface intersects itself: cells ", this->CellName(hit->first), " and ",
        this->CellName(hit->second), " cross or overlap (near point ", near[0], " ", near[1], " ", near[2],
        "); a polycube must bound a volume"));
    }
  }

private:
  int CellName(int c) const { return this->R.clean.sourceCell[c]; }
  int PointName(int p) const { return this->R.clean.sourcePoint[p]; }
  int CellSize(int c) const { return static_cast<int>(this->Mesh.polygons[c].size()); }

  // 1. Every cell gets the axis-and-sign label of its normal.
  void LabelCells()
  {
    const double cosTolerance = std::cos(this->Options.angleToleranceDegrees * kPi / 180.0);
    this->CellLabel.resize(this->Mesh.polygons.size());
    this->CellArea.resize(this->Mesh.polygons.size());
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      const Vec3 n = PolygonAreaNormal(this->Mesh, c);
      const double len = Norm(n);
      this->CellArea[c] = 0.5 * len;
      int axis = 0;
      for (int a = 1; a < 3; ++a)
        if (std::abs(n[a]) > std::abs(n[axis]))
          axis = a;
      const double cosine = std::abs(n[axis]) / len;
      const int label = MakeLabel(axis, n[axis] > 0 ? 1 : -1);
      if (cosine < cosTolerance)
      {
        const double degrees = std::acos(std::min(1.0, cosine)) * 180.0 / kPi;
        throw InputError(Message("cell ", this->CellName(c), " normal is ", degrees,
          " degrees from the nearest axis (", LabelName(label), "); AngleTolerance is ",
          this->Options.angleToleranceDegrees, " degrees: the input is not a polycube"));
      }
      this->CellLabel[c] = label;
    }
  }

  // 2. Faces (charts): edge-connected cells of one label. Adjacent faces must be of different axes.
  void BuildFaces()
  {
    auto& faces = this->R.polycube.faces;
    this->R.cellFace.assign(this->Mesh.polygons.size(), -1);
    for (int seed = 0; seed < static_cast<int>(this->Mesh.polygons.size()); ++seed)
    {
      if (this->R.cellFace[seed] >= 0)
        continue;
      const int faceId = static_cast<int>(faces.size());
      PolycubeFace face;
      face.label = this->CellLabel[seed];
      faces.push_back(face);
      std::vector<int> stack{ seed };
      this->R.cellFace[seed] = faceId;
      while (!stack.empty())
      {
        const int c = stack.back();
        stack.pop_back();
        for (int k = 0; k < this->CellSize(c); ++k)
        {
          const int n = this->Adj.neighborCell[c][k];
          if (this->CellLabel[n] == this->CellLabel[c] && this->R.cellFace[n] < 0)
          {
            this->R.cellFace[n] = faceId;
            stack.push_back(n);
          }
        }
      }
    }
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      for (int k = 0; k < this->CellSize(c); ++k)
      {
        const int n = this->Adj.neighborCell[c][k];
        const int lc = this->CellLabel[c], ln = this->CellLabel[n];
        if (lc != ln && LabelAxis(lc) == LabelAxis(ln))
        {
          const int a = this->Mesh.polygons[c][k];
          const int b = this->Mesh.polygons[c][(k + 1) % this->CellSize(c)];
          throw InputError(Message("faces ", this->R.cellFace[c], " and ", this->R.cellFace[n],
            " are adjacent with opposite normals (", LabelName(lc), " next to ", LabelName(ln), ") along edge (",
            this->PointName(a), ", ", this->PointName(b), "): a folded chart, not a polycube"));
        }
      }
    }

    // Plane of each face: area-weighted mean of its cells' centroids along the axis, summed as offsets from
    // the face's first point, so that a face whose points share one coordinate gets exactly that number (one
    // plane, one coordinate, bit for bit: a plain mean of equal values can differ in its last bits, and two
    // faces of one plane would then be two planes); then planarity.
    std::vector<double> sum(faces.size(), 0.0), weight(faces.size(), 0.0), reference(faces.size(), 0.0);
    std::vector<char> haveReference(faces.size(), 0);
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      const int f = this->R.cellFace[c];
      const int axis = LabelAxis(faces[f].label);
      if (!haveReference[f])
      {
        reference[f] = this->Mesh.points[this->Mesh.polygons[c][0]][axis];
        haveReference[f] = 1;
      }
      double offset = 0.0;
      for (int id : this->Mesh.polygons[c])
        offset += this->Mesh.points[id][axis] - reference[f];
      sum[f] += this->CellArea[c] * (offset / this->CellSize(c));
      weight[f] += this->CellArea[c];
    }
    this->FaceArea = weight;
    for (size_t f = 0; f < faces.size(); ++f)
      faces[f].coordinate = reference[f] + sum[f] / weight[f];
    const double tolerance = this->Options.planarityTolerance * this->Diagonal;
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      const int f = this->R.cellFace[c];
      const int axis = LabelAxis(faces[f].label);
      for (int id : this->Mesh.polygons[c])
      {
        const double off = std::abs(this->Mesh.points[id][axis] - faces[f].coordinate);
        if (off > tolerance)
        {
          throw InputError(Message("face ", f, " (", LabelName(faces[f].label), ") is not planar: point ",
            this->PointName(id), " is ", off, " from its plane ", AxisName(axis), " = ", faces[f].coordinate,
            " (PlanarityTolerance allows ", tolerance, ")"));
        }
      }
    }
  }

  // 3. For each point, its cells in counter-clockwise order around the outward normal.
  //    Next cell CCW of cell c around the point at index k is the neighbour across edge k-1 (arriving edge).
  void BuildFans()
  {
    const int nPoints = static_cast<int>(this->Mesh.points.size());
    this->FanCells.assign(nPoints, {});
    this->FanIndex.assign(nPoints, {});
    std::vector<char> started(nPoints, 0);
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      for (int k = 0; k < this->CellSize(c); ++k)
      {
        const int p = this->Mesh.polygons[c][k];
        if (started[p])
          continue;
        started[p] = 1;
        int cell = c, index = k;
        do
        {
          this->FanCells[p].push_back(cell);
          this->FanIndex[p].push_back(index);
          const int n = this->CellSize(cell);
          const int arriving = (index + n - 1) % n;
          const int next = this->Adj.neighborCell[cell][arriving];
          index = this->Adj.neighborEdge[cell][arriving]; // that edge starts at p in the neighbour
          cell = next;
        } while (cell != c);
      }
    }
  }

  // The faces around a point, consecutive repeats removed (cyclically), starting at the fan's start.
  std::vector<int> FacesAround(int p) const
  {
    std::vector<int> faces;
    for (int cell : this->FanCells[p])
    {
      const int f = this->R.cellFace[cell];
      if (faces.empty() || faces.back() != f)
        faces.push_back(f);
    }
    while (faces.size() > 1 && faces.front() == faces.back())
      faces.pop_back();
    return faces;
  }

  // 4. Corners: points where three or more faces meet, moved onto their faces' planes. Faces of one axis
  //    that touch at a point are one plane (within tolerance): they get one coordinate, so every corner
  //    of a face lies exactly on it.
  void FindCorners()
  {
    auto& corners = this->R.polycube.corners;
    auto& faces = this->R.polycube.faces;
    this->R.pointCorner.assign(this->Mesh.points.size(), -1);
    const double tolerance = 2.0 * this->Options.planarityTolerance * this->Diagonal;
    UnionFind plane(faces.size());
    std::vector<std::vector<int>> around(this->Mesh.points.size());
    for (int p = 0; p < static_cast<int>(this->Mesh.points.size()); ++p)
    {
      around[p] = this->FacesAround(p);
      if (around[p].size() < 3)
        continue;
      for (size_t i = 0; i < around[p].size(); ++i)
        for (size_t j = i + 1; j < around[p].size(); ++j)
        {
          const int a = around[p][i], b = around[p][j];
          if (a == b || LabelAxis(faces[a].label) != LabelAxis(faces[b].label))
            continue;
          if (std::abs(faces[a].coordinate - faces[b].coordinate) > tolerance)
          {
            throw InputError(Message("point ", this->PointName(p), " lies on two ", AxisName(LabelAxis(faces[a].label)),
              "-faces at different planes (faces ", a, " and ", b, " at ", faces[a].coordinate, " and ",
              faces[b].coordinate, ")"));
          }
          plane.Union(a, b);
        }
    }
    // One coordinate per class, the area-weighted mean, as offsets from the root's (exact when they agree).
    std::vector<double> sum(faces.size(), 0.0), weight(faces.size(), 0.0), reference(faces.size(), 0.0);
    for (size_t f = 0; f < faces.size(); ++f)
      reference[f] = faces[plane.Find(static_cast<int>(f))].coordinate;
    for (size_t f = 0; f < faces.size(); ++f)
    {
      const int root = plane.Find(static_cast<int>(f));
      sum[root] += this->FaceArea[f] * (faces[f].coordinate - reference[f]);
      weight[root] += this->FaceArea[f];
    }
    for (size_t f = 0; f < faces.size(); ++f)
    {
      const int root = plane.Find(static_cast<int>(f));
      faces[f].coordinate = reference[f] + sum[root] / weight[root];
    }
    for (int p = 0; p < static_cast<int>(this->Mesh.points.size()); ++p)
    {
      if (around[p].size() < 3)
        continue;
      PolycubeCorner corner;
      corner.surfacePoint = p;
      corner.faces = around[p];
      corner.position = this->Mesh.points[p];
      for (int f : around[p])
        corner.position[LabelAxis(faces[f].label)] = faces[f].coordinate;
      this->R.maxSnapDistance = std::max(this->R.maxSnapDistance, Norm(corner.position - this->Mesh.points[p]));
      this->R.pointCorner[p] = static_cast<int>(corners.size());
      corners.push_back(corner);
    }
    if (corners.empty())
    {
      throw InputError("no point has three faces meeting at it: the input has no polycube corners");
    }
  }

  bool IsFaceBoundary(int c, int k) const
  {
    return this->R.cellFace[this->Adj.neighborCell[c][k]] != this->R.cellFace[c];
  }

  // After boundary half-edge (c, k) of a face (u -> v), the next boundary half-edge of the same face
  // leaving v: turn clockwise around v through the face's own cells until a boundary edge is found.
  std::pair<int, int> NextBoundaryHalfEdge(int c, int k) const
  {
    int cell = c;
    int edge = (k + 1) % this->CellSize(c); // starts at v in cell
    while (!this->IsFaceBoundary(cell, edge))
    {
      const int n = this->Adj.neighborCell[cell][edge];
      const int ne = this->Adj.neighborEdge[cell][edge]; // v is its end; the edge after it starts at v
      cell = n;
      edge = (ne + 1) % this->CellSize(n);
    }
    return { cell, edge };
  }

  int HalfEdgeSlot(int c, int k) const { return this->SlotStart[c] + k; }

  // 5. Polycube edges: chains of face-boundary mesh edges between corners.
  void TraceEdges()
  {
    auto& poly = this->R.polycube;
    this->SlotStart.assign(this->Mesh.polygons.size() + 1, 0);
    for (size_t c = 0; c < this->Mesh.polygons.size(); ++c)
      this->SlotStart[c + 1] = this->SlotStart[c] + this->CellSize(static_cast<int>(c));
    this->HalfEdgeToEdge.assign(this->SlotStart.back(), -1);

    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      for (int k = 0; k < this->CellSize(c); ++k)
      {
        const int u = this->Mesh.polygons[c][k];
        if (!this->IsFaceBoundary(c, k) || this->HalfEdgeToEdge[this->HalfEdgeSlot(c, k)] >= 0 ||
          this->R.pointCorner[u] < 0)
          continue;
        const int edgeId = static_cast<int>(poly.edges.size());
        PolycubeEdge edge;
        edge.faces[0] = this->R.cellFace[c];
        edge.faces[1] = this->R.cellFace[this->Adj.neighborCell[c][k]];
        const int axisA = LabelAxis(poly.faces[edge.faces[0]].label);
        const int axisB = LabelAxis(poly.faces[edge.faces[1]].label);
        edge.axis = 3 - axisA - axisB;
        edge.corners[0] = this->R.pointCorner[u];
        std::vector<int> chain{ u };
        int cell = c, index = k;
        while (true)
        {
          this->HalfEdgeToEdge[this->HalfEdgeSlot(cell, index)] = edgeId;
          const int twinCell = this->Adj.neighborCell[cell][index];
          this->HalfEdgeToEdge[this->HalfEdgeSlot(twinCell, this->Adj.neighborEdge[cell][index])] = edgeId;
          const int v = this->Mesh.polygons[cell][(index + 1) % this->CellSize(cell)];
          chain.push_back(v);
          if (this->R.pointCorner[v] >= 0)
            break;
          std::tie(cell, index) = this->NextBoundaryHalfEdge(cell, index);
          const int other = this->R.cellFace[this->Adj.neighborCell[cell][index]];
          if (other != edge.faces[1] || this->R.cellFace[cell] != edge.faces[0])
          {
            throw InputError(Message("internal inconsistency: the boundary of face ", edge.faces[0],
              " changes neighbour at point ", this->PointName(v), ", which is not a corner"));
          }
        }
        edge.corners[1] = this->R.pointCorner[chain.back()];
        this->CheckStraight(edge, chain);
        const Vec3 d = AxisVector(edge.axis,
          poly.corners[edge.corners[1]].position[edge.axis] > poly.corners[edge.corners[0]].position[edge.axis]
            ? 1.0
            : -1.0);
        const int labelA = poly.faces[edge.faces[0]].label, labelB = poly.faces[edge.faces[1]].label;
        const Vec3 intoA = Cross(AxisVector(axisA, LabelSign(labelA)), d);
        edge.convex = Dot(intoA, AxisVector(axisB, LabelSign(labelB))) < 0;
        poly.edges.push_back(edge);
      }
    }
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      for (int k = 0; k < this->CellSize(c); ++k)
      {
        if (this->IsFaceBoundary(c, k) && this->HalfEdgeToEdge[this->HalfEdgeSlot(c, k)] < 0)
        {
          const int u = this->Mesh.polygons[c][k];
          throw InputError(Message("the boundary between faces ", this->R.cellFace[c], " and ",
            this->R.cellFace[this->Adj.neighborCell[c][k]], " is a closed curve with no corner (through point ",
            this->PointName(u), "): not a polycube"));
        }
      }
    }
  }

  // A polycube edge is a straight segment along its axis: the chain must move monotonically along it.
  void CheckStraight(const PolycubeEdge& edge, const std::vector<int>& chain) const
  {
    const auto& corners = this->R.polycube.corners;
    const double start = corners[edge.corners[0]].position[edge.axis];
    const double end = corners[edge.corners[1]].position[edge.axis];
    const double length = std::abs(end - start);
    if (!(length > 1e-12 * this->Diagonal))
    {
      throw InputError(Message("the polycube edge between corners ", edge.corners[0], " and ", edge.corners[1],
        " (faces ", edge.faces[0], " and ", edge.faces[1], ") has zero length"));
    }
    const double sign = end > start ? 1.0 : -1.0;
    for (size_t i = 1; i < chain.size(); ++i)
    {
      const double step = sign * (this->Mesh.points[chain[i]][edge.axis] - this->Mesh.points[chain[i - 1]][edge.axis]);
      if (step <= 0)
      {
        throw InputError(Message("the polycube edge between faces ", edge.faces[0], " and ", edge.faces[1],
          " is not straight: it turns back along ", AxisName(edge.axis), " at point ",
          this->PointName(chain[i - 1])));
      }
    }
  }

  // 6. Each face's boundary loops as corner lists; outer loop first (positive area seen from outside).
  void TraceLoops()
  {
    auto& poly = this->R.polycube;
    std::vector<char> visited(this->SlotStart.back(), 0);
    std::vector<std::vector<std::vector<int>>> loops(poly.faces.size());
    std::vector<std::vector<double>> areas(poly.faces.size());
    std::vector<int> boundaryOccurrences(poly.faces.size(), 0);
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      for (int k = 0; k < this->CellSize(c); ++k)
      {
        if (!this->IsFaceBoundary(c, k) || visited[this->HalfEdgeSlot(c, k)])
          continue;
        const int f = this->R.cellFace[c];
        std::vector<int> loop;
        int cell = c, index = k;
        while (!visited[this->HalfEdgeSlot(cell, index)])
        {
          visited[this->HalfEdgeSlot(cell, index)] = 1;
          ++boundaryOccurrences[f];
          const int u = this->Mesh.polygons[cell][index];
          if (this->R.pointCorner[u] >= 0)
            loop.push_back(this->R.pointCorner[u]);
          std::tie(cell, index) = this->NextBoundaryHalfEdge(cell, index);
        }
        if (loop.size() < 4)
        {
          throw InputError(Message("a boundary loop of face ", f, " has ", loop.size(),
            " corners; an axis-aligned polygon needs at least 4"));
        }
        std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
        areas[f].push_back(this->LoopArea(poly.faces[f].label, loop));
        loops[f].push_back(std::move(loop));
      }
    }
    std::vector<int> cellsOfFace(poly.faces.size(), 0);
    std::vector<std::vector<int>> interiorPoints(poly.faces.size());
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
      ++cellsOfFace[this->R.cellFace[c]];
    for (size_t f = 0; f < poly.faces.size(); ++f)
    {
      int outer = -1, nOuter = 0;
      for (size_t l = 0; l < loops[f].size(); ++l)
      {
        if (areas[f][l] > 0)
        {
          ++nOuter;
          outer = static_cast<int>(l);
        }
      }
      if (nOuter != 1)
      {
        throw InputError(Message("face ", f, " (", LabelName(poly.faces[f].label), ") has ", nOuter,
          " outer boundary loops among ", loops[f].size(), "; a polycube face is one polygon with holes"));
      }
      poly.faces[f].loops.push_back(loops[f][outer]);
      for (size_t l = 0; l < loops[f].size(); ++l)
        if (static_cast<int>(l) != outer)
          poly.faces[f].loops.push_back(loops[f][l]);
    }
    this->CheckFaceTopology(loops, boundaryOccurrences);
  }

  // A face must be a disk with holes: with boundary points counted once per loop visit,
  // V - E + F = 2 - (number of loops). A face with a handle (or a tube) fails this.
  void CheckFaceTopology(const std::vector<std::vector<std::vector<int>>>& loops,
    const std::vector<int>& boundaryOccurrences) const
  {
    const auto& faces = this->R.polycube.faces;
    std::vector<long> v(faces.size(), 0), e(faces.size(), 0), fc(faces.size(), 0);
    for (int c = 0; c < static_cast<int>(this->Mesh.polygons.size()); ++c)
    {
      const int f = this->R.cellFace[c];
      ++fc[f];
      for (int k = 0; k < this->CellSize(c); ++k)
      {
        // interior edges are seen twice (once from each cell), boundary edges once
        e[f] += this->IsFaceBoundary(c, k) ? 2 : 1;
      }
    }
    for (int p = 0; p < static_cast<int>(this->Mesh.points.size()); ++p)
    {
      const std::vector<int> around = this->FacesAround(p);
      if (around.size() == 1)
        ++v[around[0]];
    }
    for (size_t f = 0; f < faces.size(); ++f)
    {
      const long chi = v[f] + boundaryOccurrences[f] - e[f] / 2 + fc[f];
      const long expected = 2 - static_cast<long>(loops[f].size());
      if (chi != expected)
      {
        throw InputError(Message("face ", f, " (", LabelName(faces[f].label),
          ") is not a planar polygon with holes (Euler characteristic ", chi, ", expected ", expected, ")"));
      }
    }
  }

  // Signed area of a loop in the face's plane, positive when counter-clockwise seen from outside.
  double LoopArea(int label, const std::vector<int>& loop) const
  {
    const int axis = LabelAxis(label);
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    double area = 0.0;
    const auto& corners = this->R.polycube.corners;
    for (size_t i = 0; i < loop.size(); ++i)
    {
      const Vec3& a = corners[loop[i]].position;
      const Vec3& b = corners[loop[(i + 1) % loop.size()]].position;
      area += a[u] * b[w] - b[u] * a[w];
    }
    return 0.5 * area * LabelSign(label);
  }

  // 7. Corner types from the convexity of their edges; faces and edges in CCW order.
  void ClassifyCorners()
  {
    auto& poly = this->R.polycube;
    for (auto& corner : poly.corners)
    {
      const int p = corner.surfacePoint;
      // Walking the fan CCW, a boundary leaving edge starts a new face: faces[j] lies between edges[j]
      // and edges[j + 1].
      corner.edges.clear();
      corner.faces.clear();
      for (size_t i = 0; i < this->FanCells[p].size(); ++i)
      {
        const int cell = this->FanCells[p][i];
        const int k = this->FanIndex[p][i]; // the edge leaving p in this cell
        if (this->IsFaceBoundary(cell, k))
        {
          corner.edges.push_back(this->HalfEdgeToEdge[this->HalfEdgeSlot(cell, k)]);
          corner.faces.push_back(this->R.cellFace[cell]);
        }
      }
      if (corner.edges.size() == 3 && corner.faces.size() == 3)
      {
        int convex = 0;
        for (int e : corner.edges)
          convex += poly.edges[e].convex ? 1 : 0;
        static const CornerType byConvexCount[4] = { CornerType::ThreeConcave, CornerType::OneConvexTwoConcave,
          CornerType::TwoConvexOneConcave, CornerType::ThreeConvex };
        corner.type = byConvexCount[convex];
      }
      else
      {
        corner.type = CornerType::Other;
      }
    }
  }

  const ExtractionOptions& Options;
  ExtractionResult& R;
  SurfaceMesh& Mesh;
  EdgeAdjacency Adj;
  double Diagonal = 0.0;
  std::vector<int> CellLabel;
  std::vector<double> CellArea;
  std::vector<double> FaceArea;
  std::vector<std::vector<int>> FanCells, FanIndex;
  std::vector<int> SlotStart;
  std::vector<int> HalfEdgeToEdge;
};

} // namespace

bool IsAxisAligned(const SurfaceMesh& surface, double angleToleranceDegrees)
{
  const double cosine = std::cos(angleToleranceDegrees * 3.14159265358979323846 / 180.0);
  for (size_t c = 0; c < surface.polygons.size(); ++c)
  {
    const Vec3 n = PolygonAreaNormal(surface, static_cast<int>(c));
    const double length = Norm(n);
    if (length > 0 && std::max({ std::abs(n[0]), std::abs(n[1]), std::abs(n[2]) }) < cosine * length)
      return false;
  }
  return true;
}

ExtractionResult ExtractPolycube(const SurfaceMesh& input, const ExtractionOptions& options)
{
  ExtractionResult result;
  Extractor(options, result).Run(input);
  return result;
}

} // namespace polycube
