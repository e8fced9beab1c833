#include "Volume/WorstHexahedra.h"

#include "Common/GraphColoring.h"
#include "Common/ParallelFor.h"
#include "Volume/HexQuality.h"
#include "Volume/HexUntangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace polycube
{

namespace
{
// Rings of hexahedra around the poor ones whose points a reshaping pass moves, and its foldover-free rounds
// (the region starts untangled and settles in a few): on polycube-eval, 3 rings and 20 rounds gave B40 a worst
// of 0.336 and koala 0.208 at the end; 6 rings and 40 rounds 0.336 and 0.175, in more time.
constexpr int kReshapeRings = 3;
constexpr int kReshapeRounds = 20;
// A poor hexahedron's weight is multiplied by kImproveBelow over its scaled Jacobian, counted as no smaller than
// this (one near 0 would weigh without bound and the pass would shape nothing else). The factor's first power;
// squared was better on one mesh and worse on another (polycube-eval's worst at the end: koala 0.208 against
// 0.146, B17 0.397 against 0.495; B40 0.336 both, its mean 0.899 against 0.895); cubed, no pass was kept on B40
// or koala (the region shaped for its worst alone).
constexpr double kSmallestCounted = 0.02;

constexpr double kFirstStep = 0.25;  // of the point's shortest edge: a quarter, as a sliding point's reach
constexpr int kHalvings = 6;         // the last step a 256th of the shortest edge
// Raising the mean wants where a point should go, not the last 256th: on polycube-eval's amogus, 3 halvings (the
// last step a 32nd) raised the mean as 6 did sweep for sweep (0.9550 against 0.9551 after seven sweeps) in 2.4
// times less time; 1 raised it less a sweep and stopped at 0.9514.
constexpr int kMeanHalvings = 3;
constexpr int kMovesPerStep = 8;     // moves kept at one step before it is halved
// No edge shorter than this share of its length after the untangling: the scaled Jacobian does not see an
// edge's length, and sweep after sweep of a quarter of the shortest edge drew two points onto one another (an
// edge of 1e-16, Verdict's 1e30, on the Python tests' model).
constexpr double kShortestEdgeShare = 0.5;
constexpr double kShortfallGain = 0.01; // a sweep that takes less of the poor hexahedra's shortfall
constexpr double kWorstGain = 1e-3;     // and raises the worst by less ends it

enum class Role
{
  Fixed,   // at a feature corner, or not moved by anything
  Inner,   // in space
  Surface, // on the model's surface
  Feature  // along a sharp feature of the model
};

// Unit directions of a pattern search in a plane (t1, t2) or in space: ahead and back along each, and the
// diagonals between them.
std::vector<Vec3> PlaneDirections(const Vec3& t1, const Vec3& t2)
{
  const double d = 1.0 / std::sqrt(2.0);
  return { t1, -1.0 * t1, t2, -1.0 * t2, d * (t1 + t2), d * (t1 - t2), d * (t2 - t1), -d * (t1 + t2) };
}

std::vector<Vec3> SpaceDirections()
{
  std::vector<Vec3> directions;
  for (int a = 0; a < 3; ++a)
    for (double sign : { 1.0, -1.0 })
    {
      Vec3 e{ 0, 0, 0 };
      e[a] = sign;
      directions.push_back(e);
    }
  const double d = 1.0 / std::sqrt(3.0);
  for (double x : { d, -d })
    for (double y : { d, -d })
      for (double z : { d, -d })
        directions.push_back(Vec3{ x, y, z });
  return directions;
}

// The hexahedra around each point of a hex mesh, in order, and the point's corner in each (CSR: point p's at
// [first[p], first[p + 1])).
struct HexahedraAround
{
  std::vector<int> first, hexahedron, corner;

  HexahedraAround(const HexahedralMesh& mesh, size_t points) : first(points + 1, 0)
  {
    for (const auto& hex : mesh.hexahedra)
      for (int p : hex)
        ++first[static_cast<size_t>(p) + 1];
    for (size_t p = 0; p < points; ++p)
      first[p + 1] += first[p];
    hexahedron.resize(first.back());
    corner.resize(first.back());
    std::vector<int> filled(first.begin(), first.end() - 1);
    for (size_t h = 0; h < mesh.hexahedra.size(); ++h)
      for (int c = 0; c < 8; ++c)
      {
        const int k = filled[mesh.hexahedra[h][c]]++;
        hexahedron[static_cast<size_t>(k)] = static_cast<int>(h);
        corner[static_cast<size_t>(k)] = c;
      }
  }
};

class WorstFirst
{
public:
  WorstFirst(const HexahedralMesh& topology, std::vector<Vec3>& model, const ModelSurface* surface)
    : Topology(topology)
    , Model(model)
    , Start(model)
    , Surface(surface)
    , Roles(model.size(), Role::Fixed)
    , Elements(model.size(), -1)
    , AtPoint(topology, model.size())
    , Settled(model.size(), 0)
  {
    ScaledJacobian.resize(topology.hexahedra.size());
    for (size_t h = 0; h < topology.hexahedra.size(); ++h)
      ScaledJacobian[h] = ScaledJacobianOf(static_cast<int>(h));
  }

  void SetRole(int p, Role role) { Roles[static_cast<size_t>(p)] = role; }

  double Worst() const
  {
    return ScaledJacobian.empty() ? 0.0 : *std::min_element(ScaledJacobian.begin(), ScaledJacobian.end());
  }

  // How far the poor hexahedra fall short of kImproveBelow, summed.
  double Shortfall() const
  {
    double sum = 0.0;
    for (double sj : ScaledJacobian)
      sum += std::max(0.0, kImproveBelow - sj);
    return sum;
  }

  double Mean() const
  {
    double sum = 0.0;
    for (double sj : ScaledJacobian)
      sum += sj;
    return ScaledJacobian.empty() ? 0.0 : sum / static_cast<double>(ScaledJacobian.size());
  }

  // One sweep over the points of the hexahedra below kImproveBelow, the worst first; the moves kept. A point
  // searched without a move is searched again only once a hexahedron at it has changed: from the same places
  // the search finds the same nothing, so skipping it changes no result.
  int Sweep()
  {
    std::vector<std::pair<double, int>> order;
    std::vector<char> listed(Model.size(), 0);
    for (size_t h = 0; h < Topology.hexahedra.size(); ++h)
      if (ScaledJacobian[h] < kImproveBelow)
        for (int p : Topology.hexahedra[h])
          if (Roles[static_cast<size_t>(p)] != Role::Fixed && !listed[static_cast<size_t>(p)])
          {
            listed[static_cast<size_t>(p)] = 1;
            order.emplace_back(Around(p), p);
          }
    std::sort(order.begin(), order.end());
    int moves = 0;
    for (const auto& entry : order)
      if (!Settled[static_cast<size_t>(entry.second)]) // at its turn: a move before it may have unsettled it
        moves += Search(entry.second, kHalvings);
    return moves;
  }

  // One sweep over every point that may move, a colour class of `colours` (ColourClasses) at a time: points of
  // one colour share no hexahedron, so none's search reads what another's moves, and they run side by side
  // (the same result on any number of threads); with kMeanHalvings; the moves kept.
  int SweepByColour(const std::vector<std::vector<int>>& colours)
  {
    int moves = 0;
    for (const std::vector<int>& points : colours)
    {
      std::vector<int> moved(points.size(), 0);
      ParallelFor(points.size(), [&](size_t i) {
        if (!Settled[static_cast<size_t>(points[i])]) // as Sweep's: an earlier colour's move may have unsettled it
          moved[i] = Improve(points[i], kMeanHalvings);
      });
      for (size_t i = 0; i < points.size(); ++i)
      {
        Settled[static_cast<size_t>(points[i])] = 1;
        if (moved[i] > 0)
          Unsettle(points[i]);
        moves += moved[i];
      }
    }
    return moves;
  }

  // The points that may move (those of a hexahedron, not fixed), by greedy colour of the graph of points that
  // share a hexahedron, each colour's in index order: made once, the roles set.
  std::vector<std::vector<int>> ColourClasses() const
  {
    std::vector<std::vector<int>> neighbours(Model.size());
    for (size_t p = 0; p < Model.size(); ++p)
    {
      for (int k = AtPoint.first[p]; k < AtPoint.first[p + 1]; ++k)
        for (int q : Topology.hexahedra[static_cast<size_t>(AtPoint.hexahedron[k])])
          if (q != static_cast<int>(p))
            neighbours[p].push_back(q);
      std::sort(neighbours[p].begin(), neighbours[p].end());
      neighbours[p].erase(std::unique(neighbours[p].begin(), neighbours[p].end()), neighbours[p].end());
    }
    const std::vector<int> colouring = GreedyColoring(neighbours);
    std::vector<std::vector<int>> colours;
    for (size_t p = 0; p < colouring.size(); ++p)
      if (Roles[p] != Role::Fixed && AtPoint.first[p] < AtPoint.first[p + 1])
      {
        if (colours.size() <= static_cast<size_t>(colouring[p]))
          colours.resize(static_cast<size_t>(colouring[p]) + 1);
        colours[static_cast<size_t>(colouring[p])].push_back(static_cast<int>(p));
      }
    return colours;
  }

private:
  // Hexahedron h's scaled Jacobian, its point at `corner` (-1: none) moved to `at`.
  double ScaledJacobianOf(int h, int corner = -1, const Vec3& at = Vec3{ 0, 0, 0 }) const
  {
    const auto& hex = Topology.hexahedra[static_cast<size_t>(h)];
    std::array<Vec3, 8> corners;
    for (int c = 0; c < 8; ++c)
      corners[c] = c == corner ? at : Model[static_cast<size_t>(hex[c])];
    return HexScaledJacobian(corners);
  }

  // The smallest scaled Jacobian of the hexahedra around p, as they are.
  double Around(int p) const
  {
    double least = INFINITY;
    for (int k = AtPoint.first[p]; k < AtPoint.first[p + 1]; ++k)
      least = std::min(least, ScaledJacobian[static_cast<size_t>(AtPoint.hexahedron[k])]);
    return least;
  }

  // What a place of p is worth: the smallest scaled Jacobian of the hexahedra around it up to kImproveBelow
  // first, then their mean (so a point whose hexahedra are all above it moves to even them out, and one
  // below gives its good hexahedra no more than its poor ones need).
  struct Worth
  {
    double least = INFINITY, mean = 0.0;
    bool operator>(const Worth& o) const
    {
      const double a = std::min(least, kImproveBelow), b = std::min(o.least, kImproveBelow);
      return a > b || (a == b && mean > o.mean);
    }
  };

  // Worth nothing (never kept) when an edge at p would be shorter than kShortestEdgeShare of its start.
  Worth WorthAt(int p, const Vec3& at) const
  {
    Worth worth;
    for (int k = AtPoint.first[p]; k < AtPoint.first[p + 1]; ++k)
    {
      const auto& hex = Topology.hexahedra[static_cast<size_t>(AtPoint.hexahedron[k])];
      for (int n : kHexCornerNeighbours[AtPoint.corner[k]])
      {
        const size_t q = static_cast<size_t>(hex[n]);
        if (Norm(at - Model[q]) < kShortestEdgeShare * Norm(Start[static_cast<size_t>(p)] - Start[q]))
          return Worth{ -INFINITY, -INFINITY };
      }
      const double sj = ScaledJacobianOf(AtPoint.hexahedron[k], AtPoint.corner[k], at);
      worth.least = std::min(worth.least, sj);
      worth.mean += sj;
    }
    worth.mean /= std::max(1, AtPoint.first[p + 1] - AtPoint.first[p]);
    return worth;
  }

  double ShortestEdge(int p) const
  {
    double shortest = INFINITY;
    for (int k = AtPoint.first[p]; k < AtPoint.first[p + 1]; ++k)
    {
      const auto& hex = Topology.hexahedra[static_cast<size_t>(AtPoint.hexahedron[k])];
      for (int n : kHexCornerNeighbours[AtPoint.corner[k]])
        shortest = std::min(shortest, Norm(Model[static_cast<size_t>(hex[n])] - Model[static_cast<size_t>(p)]));
    }
    return shortest;
  }

  // Where p goes for a move of `length` along `direction` (unit), and the triangle or feature edge it ends on.
  Vec3 Moved(int p, const Vec3& direction, double length, int* element) const
  {
    const Vec3& from = Model[static_cast<size_t>(p)];
    switch (Roles[static_cast<size_t>(p)])
    {
      case Role::Surface:
      {
        // In the plane of the triangle it is on now (a move kept may have walked it onto another).
        const int triangle = Elements[static_cast<size_t>(p)];
        const Vec3 n = Surface->Normal(triangle);
        const Vec3 tangent = direction - Dot(direction, n) * n;
        const double size = Norm(tangent);
        if (!(size > 1e-3))
        {
          *element = triangle;
          return from;
        }
        return Surface->WalkOnSurface(from, triangle, (length / size) * tangent, element);
      }
      case Role::Feature:
        return Surface->WalkOnFeature(from, Elements[static_cast<size_t>(p)], direction, length, element);
      default:
        *element = -1;
        return from + length * direction;
    }
  }

  // The search's directions at p where it is now.
  std::vector<Vec3> Directions(int p)
  {
    const Vec3& at = Model[static_cast<size_t>(p)];
    switch (Roles[static_cast<size_t>(p)])
    {
      case Role::Surface:
      {
        int triangle = 0;
        Surface->Closest(at, &triangle);
        Elements[static_cast<size_t>(p)] = triangle;
        const Vec3 n = Surface->Normal(triangle);
        const Vec3 t = TangentDirection(n);
        return PlaneDirections(t, Cross(n, t));
      }
      case Role::Feature:
      {
        Vec3 direction{ 0, 0, 0 };
        int edge = -1;
        if (Surface->Feature(at, &direction, &edge) != ModelSurface::FeaturePlace::Curve)
          return {}; // at a corner of the features, or no longer on one: it stays
        Elements[static_cast<size_t>(p)] = edge;
        return { direction, -1.0 * direction };
      }
      default:
        return SpaceDirections();
    }
  }

  // The search at p, its points' settling kept.
  int Search(int p, int halvings)
  {
    Settled[static_cast<size_t>(p)] = 1;
    const int moves = Improve(p, halvings);
    if (moves > 0)
      Unsettle(p);
    return moves;
  }

  // The points of the hexahedra at p (p among them: its next search starts from a larger step) are to be
  // searched again.
  void Unsettle(int p)
  {
    for (int k = AtPoint.first[p]; k < AtPoint.first[p + 1]; ++k)
      for (int q : Topology.hexahedra[static_cast<size_t>(AtPoint.hexahedron[k])])
        Settled[static_cast<size_t>(q)] = 0;
  }

  // The pattern search at p, the step halved `halvings` times; the moves kept. It writes p's place and element
  // and the scaled Jacobians of the hexahedra at p, nothing else.
  int Improve(int p, int halvings)
  {
    const std::vector<Vec3> directions = Directions(p);
    if (directions.empty())
      return 0;
    Worth current = WorthAt(p, Model[static_cast<size_t>(p)]);
    double step = kFirstStep * ShortestEdge(p);
    int moves = 0;
    for (int halving = 0; halving <= halvings && step > 0; ++halving, step *= 0.5)
      for (int move = 0; move < kMovesPerStep; ++move)
      {
        Worth best = current;
        Vec3 bestAt{ 0, 0, 0 };
        int bestElement = -1;
        for (const Vec3& d : directions)
        {
          int element = -1;
          const Vec3 at = Moved(p, d, step, &element);
          const Worth worth = WorthAt(p, at);
          if (worth > best)
          {
            best = worth;
            bestAt = at;
            bestElement = element;
          }
        }
        if (!(best > current))
          break;
        Model[static_cast<size_t>(p)] = bestAt;
        Elements[static_cast<size_t>(p)] = bestElement;
        for (int k = AtPoint.first[p]; k < AtPoint.first[p + 1]; ++k)
          ScaledJacobian[static_cast<size_t>(AtPoint.hexahedron[k])] = ScaledJacobianOf(AtPoint.hexahedron[k]);
        current = best;
        ++moves;
      }
    return moves;
  }

  const HexahedralMesh& Topology;
  std::vector<Vec3>& Model;
  const std::vector<Vec3> Start; // where the points were after the untangling
  const ModelSurface* Surface;
  std::vector<Role> Roles;
  std::vector<int> Elements; // per point on the surface or a feature: its triangle or feature edge
  const HexahedraAround AtPoint; // the hexahedra at each point
  std::vector<char> Settled;     // per point: searched without a move, nothing at it changed since
  std::vector<double> ScaledJacobian;
};

// The roles of the points in a search: inner points in space, sliding ones on the surface or along a feature.
void SetRoles(WorstFirst& search, const std::vector<char>& movable, const std::vector<Vec3>& model,
  const ModelSurface* surface, const std::vector<int>& sliding, const std::vector<char>& followsFeature)
{
  for (size_t p = 0; p < movable.size(); ++p)
    if (movable[p])
      search.SetRole(static_cast<int>(p), Role::Inner);
  if (surface)
    for (int p : sliding)
    {
      const bool follows = followsFeature.empty() || followsFeature[static_cast<size_t>(p)];
      search.SetRole(p, follows && surface->OnFeature(model[static_cast<size_t>(p)]) ? Role::Feature : Role::Surface);
    }
}
} // namespace

WorstImproveResult ImproveWorstHexahedra(const HexahedralMesh& topology, const std::vector<char>& movable,
  std::vector<Vec3>& model, int sweeps, const ModelSurface* surface, const std::vector<int>& sliding,
  const std::vector<char>& followsFeature, const std::function<void(int, double)>& progress)
{
  WorstFirst search(topology, model, surface);
  SetRoles(search, movable, model, surface, sliding, followsFeature);
  WorstImproveResult result;
  result.before = result.after = search.Worst();
  double shortfall = search.Shortfall();
  for (int sweep = 0; sweep < sweeps && shortfall > 0; ++sweep)
  {
    if (sweep > 0 && progress)
      progress(sweep, result.after);
    const int moves = search.Sweep();
    const double left = search.Shortfall();
    result.moves += moves;
    ++result.sweeps;
    const double worst = search.Worst();
    const bool gained = left < (1.0 - kShortfallGain) * shortfall || worst >= result.after + kWorstGain;
    result.after = worst;
    shortfall = left;
    if (moves == 0 || !gained)
      break;
  }
  return result;
}

MeanRaiseResult RaiseMeanScaledJacobian(const HexahedralMesh& topology, const std::vector<char>& movable,
  std::vector<Vec3>& model, int sweeps, const ModelSurface* surface, const std::vector<int>& sliding,
  const std::vector<char>& followsFeature, const std::function<void(int, double)>& progress)
{
  WorstFirst search(topology, model, surface);
  SetRoles(search, movable, model, surface, sliding, followsFeature);
  MeanRaiseResult result;
  result.before = result.after = search.Mean();
  const std::vector<std::vector<int>> colours = sweeps > 0 ? search.ColourClasses() : std::vector<std::vector<int>>{};
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    if (sweep > 0 && progress)
      progress(sweep, result.after);
    const int moves = search.SweepByColour(colours);
    const double mean = search.Mean();
    result.moves += moves;
    ++result.sweeps;
    const bool gained = mean >= result.after + kMeanGain;
    result.after = mean;
    if (moves == 0 || !gained)
      break;
  }
  return result;
}

WorstReshapeResult ReshapeAroundWorstHexahedra(const HexahedralMesh& reference, const std::vector<char>& movable,
  double scale, std::vector<Vec3>& model, int passes, const ModelSurface* surface, const std::vector<int>& sliding,
  const std::vector<char>& followsFeature, const std::function<void(int, double)>& progress)
{
  HexahedralMesh mesh = reference; // the topology, with the model's points
  mesh.points = model;
  WorstReshapeResult result;
  result.quality = MeasureHexQuality(mesh);
  const size_t hexahedra = mesh.hexahedra.size();
  const HexahedraAround around(mesh, model.size());
  std::vector<char> isSliding(model.size(), 0);
  for (int p : sliding)
    isSliding[p] = 1;
  std::vector<double> weight(hexahedra, 1.0);
  for (int pass = 0; pass < passes; ++pass)
  {
    if (pass > 0 && progress)
      progress(pass, result.quality.minimum);
    const HexQuality& now = result.quality;
    if (!(now.minimum < kImproveBelow) || now.inverted > 0)
      break; // nothing poor; or folded, which is the untangling's to say
    std::vector<char> near(hexahedra, 0);
    for (size_t h = 0; h < hexahedra; ++h)
      if (now.scaledJacobian[h] < kImproveBelow)
      {
        weight[h] *= kImproveBelow / std::max(now.scaledJacobian[h], kSmallestCounted);
        near[h] = 1;
      }
    for (int ring = 0; ring < kReshapeRings; ++ring)
    {
      std::vector<char> grown = near;
      for (size_t h = 0; h < hexahedra; ++h)
        if (near[h])
          for (int p : mesh.hexahedra[h])
            for (int k = around.first[p]; k < around.first[p + 1]; ++k)
              grown[around.hexahedron[k]] = 1;
      near.swap(grown);
    }
    // A point moves when every hexahedron at it is near: the region's rim stays, so the far mesh is untouched.
    std::vector<char> moves(model.size(), 0);
    std::vector<int> slides;
    for (size_t p = 0; p < model.size(); ++p)
    {
      const auto begin = around.hexahedron.begin() + around.first[p];
      const auto end = around.hexahedron.begin() + around.first[p + 1];
      if (begin == end || !(movable[p] || isSliding[p]))
        continue;
      if (!std::all_of(begin, end, [&](int h) { return near[h] != 0; }))
        continue;
      if (movable[p])
        moves[p] = 1;
      else
        slides.push_back(static_cast<int>(p));
    }
    std::vector<Vec3> trial = model;
    UntangleHexMesh(reference, moves, scale, trial, kReshapeRounds, surface, slides, followsFeature, nullptr, &weight);
    mesh.points = trial;
    HexQuality reshaped = MeasureHexQuality(mesh);
    if (reshaped.inverted > 0 || !(reshaped.minimum > now.minimum))
      break;
    model = std::move(trial);
    result.quality = std::move(reshaped);
    ++result.passes;
  }
  return result;
}

} // namespace polycube
