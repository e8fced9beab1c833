#include "Alignment/PlaneMerge.h"

#include "Alignment/PolycubeValidation.h"
#include "Common/Error.h"
#include "Common/ParallelFor.h"
#include "Layout/BaseComplex.h"
#include "Mesh/HausdorffDistance.h"
#include "Polycube/PlaneRanks.h"
#include "Mesh/SelfIntersection.h"
#include "Polycube/PolycubeGeometry.h"
#include "Polycube/PolycubeSurface.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

namespace polycube
{

namespace
{

using Clock = std::chrono::steady_clock;

// A partition of one axis's levels into runs of consecutive levels: run[level] = index of its run.
struct AxisRuns
{
  std::vector<int> start; // per run: its first level
  std::vector<int> run;   // per level: its run
  std::vector<double> x;  // per run: its coordinate (the middle of its span, unless moved by Descend)
};

struct Partition
{
  AxisRuns axis[3];
};

// One evaluated partition.
struct Candidate
{
  std::string name;
  Partition partition;
  Polycube polycube;
  int64_t patches = 0;
  HausdorffResult distance;
  int merged = 0;    // levels merged away (input levels - output levels)
  bool valid = true; // no collapse or contact was found (the full validation comes at the end)
  std::string invalid;
  std::pair<int, int> contact{ -1, -1 }; // two corners that collapsed, or come nearest where faces touch
  std::vector<int> farFaces;             // the faces where the distance is realized (both ways)
};

class PlaneMerger
{
public:
  PlaneMerger(const Polycube& input, const std::vector<CandidatePair>* candidates,
    const std::vector<PlaneGuard>* guards, const PlaneMergeOptions& options,
    const std::function<void(double, const std::string&)>& progress)
    : Input(input)
    , Options(options)
    , Progress(progress)
    , Start(Clock::now())
    , Ranks(RankPlanes(input))
    , InputSurface(PolycubeSurface(input, &this->InputTriangleFace))
  {
    this->Diagonal = PolycubeDiagonal(input);
    this->ErrorBound = options.relativeErrorBound * this->Diagonal;
    this->SetUpAllowedGaps(candidates);
    this->SetUpGuards(guards);
  }

  AlignmentResult Run()
  {
    AlignmentResult result;
    result.inputPatches = static_cast<int>(LayoutPatches(this->Input));
    Candidate none = this->Evaluate("input", this->Singletons());
    std::vector<Candidate> accepted{ none };
    // Windows beyond 2D too: a small or narrow face can move farther than D with the surface still within D
    // of the input (its points stay near the faces around it).
    const double factors[] = { 3.0, 2.0, 1.5, 1.25, 1.0, 0.85, 0.7, 1.0 / std::sqrt(3.0), 0.5, 0.4, 0.3, 0.2, 0.1 };
    const int total = static_cast<int>(sizeof(factors) / sizeof(factors[0])) + 2;
    int done = 0;
    std::vector<Candidate> far; // valid, but farther than the distance: moved nearer below
    std::vector<std::string> seen;
    if (this->Options.maxDistance > 0)
      for (double f : factors)
      {
        if (this->TimeUp())
          break;
        const double window = 2.0 * this->Options.maxDistance * f;
        const Partition partition = this->Windowed(window);
        const std::string key = Key(partition);
        ++done;
        if (std::find(seen.begin(), seen.end(), key) != seen.end())
          continue; // a wider window that merged nothing more
        seen.push_back(key);
        Candidate c = this->Repaired(this->Evaluate(Message("window ", f), partition));
        result.steps.push_back(this->Report(c, Message("runs of span at most ", this->Percent(window), "% of the diagonal")));
        this->Say(static_cast<double>(done) / total, Message("window ", f, " x 2D: ", this->Describe(c)));
        (this->WithinDistance(c) ? accepted : far).push_back(std::move(c));
      }
    std::stable_sort(accepted.begin(), accepted.end(), Better);
    // The far ones with fewer patches than the best within the distance, fewest first: moving runs (not
    // splitting them) may bring one within it. Moving runs shaves a little off the distance, not half of it:
    // hopeless ones are left. The descents are independent (hundreds of distance measurements each): they run
    // side by side first, then are taken in this order as one thread would, so the result is the same.
    std::stable_sort(far.begin(), far.end(), Better);
    auto worthMoving = [&](const Candidate& c) {
      return c.valid && c.patches < accepted.front().patches && c.distance.estimate <= 1.5 * this->Options.maxDistance;
    };
    std::vector<char> speculative(far.size(), 0);
    for (size_t k = 0; k < far.size(); ++k)
      speculative[k] = worthMoving(far[k]); // accepted.front() only gets better below: a superset
    std::vector<Candidate> descended = this->DescendSideBySide(far, speculative);
    for (size_t k = 0; k < far.size(); ++k)
    {
      if (!worthMoving(far[k]) || this->TimeUp())
        continue;
      Candidate moved = std::move(descended[k]);
      moved.name += ", runs moved";
      result.steps.push_back(this->Report(moved, "runs moved towards the faces farthest from the input"));
      if (this->WithinDistance(moved))
      {
        accepted.insert(accepted.begin(), std::move(moved));
        std::stable_sort(accepted.begin(), accepted.end(), Better);
      }
    }
    if (this->Options.maxDistance > 0 && !this->TimeUp())
    {
      Candidate refined = this->Refine(accepted.front());
      result.steps.push_back(this->Report(refined, "neighbouring runs merged while the patches fall"));
      this->Say(static_cast<double>(++done) / total, Message("refined: ", this->Describe(refined)));
      if (this->WithinDistance(refined))
        accepted.insert(accepted.begin(), std::move(refined));
      std::stable_sort(accepted.begin(), accepted.end(), Better);
    }
    // The best that passes validation (the input always does).
    for (const Candidate& c : accepted)
    {
      const bool isInput = c.merged == 0;
      const ValidationResult v = isInput ? ValidationResult{ true, "", 0.0, 0.0, 0 } : ValidatePolycube(c.polycube, this->Input, this->Options.useTetGen);
      if (!v.valid)
      {
        result.warnings.push_back(Message("the merge '", c.name, "' (", c.patches, " patches) was not valid: ",
          v.failedCheck, "; the next best was taken"));
        continue;
      }
      StepReport final = this->Report(c, "the output");
      final.step = "f";
      final.accepted = true;
      result.steps.push_back(final);
      result.polycube = c.polycube;
      result.distance = c.distance;
      result.outputPatches = result.optimizedPatches = static_cast<int>(c.patches);
      result.totalAlignments = c.merged;
      result.valid = true;
      break;
    }
    if (!result.valid)
      throw std::logic_error("internal error: not even the input polycube passed validation; please report it");
    result.totalSeconds = this->Elapsed();
    this->Say(1.0, Message("planes merged: ", result.totalAlignments, ", ", result.outputPatches, " patches"));
    return result;
  }

private:
  // Messages give lengths in % of the diagonal: the library works in grid units, which the user never sees.
  double Percent(double gridLength) const { return 100.0 * gridLength / this->Diagonal; }

  // "642 patches at 2.77% of the diagonal (over 2%)"
  std::string Describe(const Candidate& c) const
  {
    if (!c.valid)
      return Message(c.patches, " patches, not valid: ", c.invalid);
    return Message(c.patches, " patches at ", this->Percent(c.distance.estimate), "% of the diagonal",
      this->WithinDistance(c) ? "" : Message(" (over ", this->Percent(this->Options.maxDistance), "%)"));
  }

  static std::string Key(const Partition& p)
  {
    std::string key;
    for (const auto& axis : p.axis)
    {
      for (int s : axis.start)
        key += std::to_string(s) + ",";
      key += "|";
    }
    return key;
  }

  static bool Better(const Candidate& a, const Candidate& b)
  {
    if (a.patches != b.patches)
      return a.patches < b.patches;
    return a.distance.estimate < b.distance.estimate;
  }

  double Elapsed() const { return std::chrono::duration<double>(Clock::now() - this->Start).count(); }
  bool TimeUp() const { return this->Options.timeLimitSeconds > 0 && this->Elapsed() > this->Options.timeLimitSeconds; }
  void Say(double fraction, const std::string& message) const
  {
    if (this->Progress)
      this->Progress(fraction, message);
  }

  // The distance is an upper bound (CGAL's estimate plus its error bound): never farther than asked.
  bool WithinDistance(const Candidate& c) const
  {
    return c.valid && c.distance.UpperBound() <= this->Options.maxDistance;
  }

  int Levels(int axis) const { return static_cast<int>(this->Ranks.planes[axis].size()); }
  double Plane(int axis, int level) const { return this->Ranks.planes[axis][level]; }

  // A gap (between level g and g + 1) may close when a candidate pair spans it.
  void SetUpAllowedGaps(const std::vector<CandidatePair>* candidates)
  {
    std::vector<CandidatePair> computed;
    if (!candidates)
    {
      computed = ComputePlaneOrderPairs(this->Input);
      candidates = &computed;
    }
    for (int a = 0; a < 3; ++a)
      this->GapAllowed[a].assign(std::max(0, this->Levels(a) - 1), 0);
    for (const CandidatePair& p : *candidates)
    {
      if (p.state != PairState::Attract || p.axis < 0 || p.axis > 2 || p.a < 0 || p.b < 0 ||
        p.a >= static_cast<int>(this->Input.corners.size()) || p.b >= static_cast<int>(this->Input.corners.size()))
        continue;
      int la = this->Ranks.corner[p.a][p.axis], lb = this->Ranks.corner[p.b][p.axis];
      if (la > lb)
        std::swap(la, lb);
      for (int g = la; g < lb; ++g)
        this->GapAllowed[p.axis][g] = 1;
    }
  }

  // Per axis and level: the highest lower level it is guarded against (-1: none).
  void SetUpGuards(const std::vector<PlaneGuard>* guards)
  {
    std::vector<PlaneGuard> computed;
    if (!guards)
    {
      computed = ComputePlaneGuards(this->Input);
      guards = &computed;
    }
    for (int a = 0; a < 3; ++a)
      this->GuardBelow[a].assign(this->Levels(a), -1);
    for (const PlaneGuard& g : *guards)
    {
      if (g.axis < 0 || g.axis > 2 || g.faces[0] < 0 || g.faces[1] < 0 ||
        g.faces[0] >= static_cast<int>(this->Input.faces.size()) || g.faces[1] >= static_cast<int>(this->Input.faces.size()))
        throw InputError("a plane guard names a face the polycube does not have (guards of another polycube?)");
      int l0 = this->FaceLevel(g.faces[0]), l1 = this->FaceLevel(g.faces[1]);
      if (l0 == l1)
        continue;
      if (l0 > l1)
        std::swap(l0, l1);
      this->GuardBelow[g.axis][l1] = std::max(this->GuardBelow[g.axis][l1], l0);
    }
  }

  int FaceLevel(int face) const
  {
    const PolycubeFace& f = this->Input.faces[face];
    return this->Ranks.corner[f.loops[0][0]][LabelAxis(f.label)];
  }

  Partition Singletons() const
  {
    Partition p;
    for (int a = 0; a < 3; ++a)
    {
      std::vector<int> starts(this->Levels(a));
      for (int l = 0; l < this->Levels(a); ++l)
        starts[l] = l;
      p.axis[a] = this->RunsFromStarts(a, starts);
    }
    return p;
  }

  // The fewest runs of span at most `window` (no guard inside a run, every gap allowed), then the least
  // sum of squared spans; per axis a dynamic programme over the levels.
  Partition Windowed(double window) const
  {
    Partition p;
    for (int a = 0; a < 3; ++a)
    {
      const int n = this->Levels(a);
      std::vector<int> runs(n + 1, 0), from(n + 1, 0);
      std::vector<double> cost(n + 1, 0.0);
      for (int e = 1; e <= n; ++e) // the prefix of levels 0..e-1, its last run s-1..e-1
      {
        runs[e] = INT32_MAX;
        int guard = -1; // the highest guard below any level of first+1..last
        for (int s = e; s >= 1; --s)
        {
          const int first = s - 1, last = e - 1;
          if (first < last)
          {
            guard = std::max(guard, this->GuardBelow[a][first + 1]);
            if (!this->GapAllowed[a][first] || guard >= first)
              break;
          }
          const double span = this->Plane(a, last) - this->Plane(a, first);
          if (span > window)
            break;
          const int r = runs[s - 1] + 1;
          const double c = cost[s - 1] + span * span;
          if (r < runs[e] || (r == runs[e] && c < cost[e]))
          {
            runs[e] = r;
            cost[e] = c;
            from[e] = s - 1;
          }
        }
      }
      std::vector<int> starts;
      for (int e = n; e > 0; e = from[e])
        starts.push_back(from[e]);
      std::reverse(starts.begin(), starts.end());
      p.axis[a] = this->RunsFromStarts(a, starts);
    }
    return p;
  }

  // The highest level below `first`.. guarded against any level in first..last (-1: none).
  int MaxGuard(int axis, int first, int last) const
  {
    int g = -1;
    for (int l = first; l <= last; ++l)
      g = std::max(g, this->GuardBelow[axis][l]);
    return g;
  }

  // Runs from their first levels, each at the middle of its span (no plane of it moves more than half).
  AxisRuns RunsFromStarts(int axis, const std::vector<int>& starts) const
  {
    AxisRuns runs;
    runs.start = starts;
    runs.run.assign(this->Levels(axis), 0);
    for (size_t r = 0; r < starts.size(); ++r)
    {
      const int end = r + 1 < starts.size() ? starts[r + 1] : this->Levels(axis);
      for (int l = starts[r]; l < end; ++l)
        runs.run[l] = static_cast<int>(r);
      runs.x.push_back(0.5 * (this->Plane(axis, starts[r]) + this->Plane(axis, end - 1)));
    }
    return runs;
  }

  // Can runs r and r + 1 of `axis` become one (no guard, every gap allowed)? Whether the surface stays
  // within the distance is measured, not assumed.
  bool CanJoin(const AxisRuns& runs, int axis, int r) const
  {
    const int first = runs.start[r];
    const int last = (r + 2 < static_cast<int>(runs.start.size()) ? runs.start[r + 2] : this->Levels(axis)) - 1;
    for (int g = first; g < last; ++g)
      if (!this->GapAllowed[axis][g])
        return false;
    return this->MaxGuard(axis, first + 1, last) < first;
  }

  // Merges neighbouring runs one gap at a time, smallest gap first, keeping each merge that lowers the
  // patch count within the distance; passes until one keeps nothing (a merge can enable another).
  Candidate Refine(Candidate best)
  {
    struct Gap
    {
      double size;
      int axis, level; // the gap after `level`
    };
    int tried = 0, kept = 0;
    for (bool improved = true; improved && !this->TimeUp();)
    {
      improved = false;
      std::vector<Gap> gaps;
      for (int a = 0; a < 3; ++a)
        for (size_t r = 0; r + 1 < best.partition.axis[a].start.size(); ++r)
        {
          const int next = best.partition.axis[a].start[r + 1];
          gaps.push_back({ this->Plane(a, next) - this->Plane(a, next - 1), a, next - 1 });
        }
      std::sort(gaps.begin(), gaps.end(), [](const Gap& x, const Gap& y) {
        return x.size != y.size ? x.size < y.size : (x.axis != y.axis ? x.axis < y.axis : x.level < y.level);
      });
      for (const Gap& g : gaps)
      {
        if (this->TimeUp())
          break;
        const AxisRuns& runs = best.partition.axis[g.axis];
        const int r = runs.run[g.level];
        if (runs.run[g.level + 1] != r + 1 || !this->CanJoin(runs, g.axis, r))
          continue;
        Partition trial = best.partition;
        std::vector<int> starts = runs.start;
        starts.erase(starts.begin() + r + 1);
        const double below = runs.x[r], above = runs.x[r + 1];
        trial.axis[g.axis] = this->RunsFromStarts(g.axis, starts);
        ++tried;
        Candidate c = this->Evaluate("refined", trial, best.patches);
        // Fewer patches but too far at the middle: the joined run may fit nearer one side (where the two
        // runs were, or between).
        for (double t : { 0.0, 1.0, 0.25, 0.75 })
        {
          if (!c.valid || c.patches >= best.patches || this->WithinDistance(c))
            break;
          Partition placed = trial;
          placed.axis[g.axis].x[r] = below + t * (above - below);
          Candidate other = this->Evaluate("refined", placed, best.patches);
          if (other.valid && other.distance.estimate < c.distance.estimate)
            c = std::move(other);
        }
        if (c.valid && c.patches < best.patches && this->WithinDistance(c))
        {
          best = std::move(c);
          ++kept;
          improved = true;
        }
      }
    }
    best.name = Message("refined (", kept, " of ", tried, " merges kept)");
    return best;
  }

  static Candidate Invalid(Candidate& c, std::pair<int, int> contact, const std::string& why)
  {
    c.valid = false;
    c.contact = contact;
    c.invalid = why;
    return std::move(c);
  }

  // Builds and measures a partition's polycube: validity (collapses, contacts), patches, and, unless the
  // patches are not below `patchesToBeat`, the distance to the input.
  Candidate Evaluate(const std::string& name, const Partition& partition, int64_t patchesToBeat = INT64_MAX) const
  {
    Candidate c;
    c.name = name;
    c.partition = partition;
    c.polycube = this->Input;
    std::vector<double> coordinate[3];
    for (int a = 0; a < 3; ++a)
    {
      const AxisRuns& runs = partition.axis[a];
      coordinate[a].resize(this->Levels(a));
      for (size_t r = 0; r < runs.start.size(); ++r)
      {
        const int first = runs.start[r];
        const int last = (r + 1 < runs.start.size() ? runs.start[r + 1] : this->Levels(a)) - 1;
        for (int l = first; l <= last; ++l)
          coordinate[a][l] = runs.x[r];
      }
      c.merged += this->Levels(a) - static_cast<int>(runs.start.size());
    }
    for (size_t i = 0; i < c.polycube.corners.size(); ++i)
      for (int a = 0; a < 3; ++a)
        c.polycube.corners[i].position[a] = coordinate[a][this->Ranks.corner[i][a]];
    for (auto& f : c.polycube.faces)
      f.coordinate = c.polycube.corners[f.loops[0][0]].position[LabelAxis(f.label)];
    if (c.merged == 0)
    {
      c.patches = LayoutPatches(this->Input);
      return c;
    }
    // Merges on two or three axes at once can close a diagonal gap that no guard of one axis sees (two
    // corners meet, an edge touches a face): the corners that collapsed, or the surface's first
    // self-intersection, say where (Repaired splits a run there).
    const auto collapsed = CoincidentCorners(c.polycube);
    if (!collapsed.empty())
      return Invalid(c, collapsed.front(), Message("corners ", collapsed.front().first, " and ", collapsed.front().second, " meet"));
    std::vector<int> triangleFace;
    SurfaceMesh surface;
    try
    {
      c.patches = LayoutPatches(c.polycube);
      if (c.patches >= patchesToBeat)
      {
        c.distance.estimate = INFINITY; // no better: not measured
        return c;
      }
      surface = PolycubeSurface(c.polycube, &triangleFace);
    }
    catch (const std::exception& e)
    {
      return Invalid(c, { -1, -1 }, e.what());
    }
    if (const auto hit = FindSelfIntersection(surface))
    {
      const auto near = NearestCorners(c.polycube, surface.polygons[hit->first], surface.polygons[hit->second]);
      return Invalid(c, near, Message("the surface touches itself near corners ", near.first, " and ", near.second));
    }
    c.distance = SymmetricHausdorffDistance(this->InputSurface, surface, this->ErrorBound);
    for (int t : { c.distance.fromA[0] })
      if (t >= 0)
        c.farFaces.push_back(this->InputTriangleFace[t]);
    for (int t : { c.distance.fromB[0] })
      if (t >= 0)
        c.farFaces.push_back(triangleFace[t]);
    return c;
  }

  // Descend of each candidate whose `which` is set (an empty candidate for the others), side by side
  // (ParallelFor); each result depends on its candidate only.
  std::vector<Candidate> DescendSideBySide(const std::vector<Candidate>& candidates, const std::vector<char>& which) const
  {
    std::vector<Candidate> result(candidates.size());
    std::vector<size_t> jobs;
    for (size_t k = 0; k < candidates.size(); ++k)
      if (which[k])
        jobs.push_back(k);
    ParallelFor(jobs.size(), [&](size_t j) { result[jobs[j]] = this->Descend(candidates[jobs[j]]); });
    return result;
  }

  // Brings a candidate's distance down by moving runs, not splitting them: where the distance is realized
  // (a face of the input far from the candidate, or one of the candidate far from the input), the merged
  // runs that place that face — its own plane's, and those of its corners on the other axes — move towards
  // the face's (or corner's) own plane in the input, half way, a quarter or all the way, while the distance
  // falls; until within the distance or no move helps.
  Candidate Descend(Candidate c) const
  {
    int evaluations = 0;
    for (int move = 0; move < 64 && evaluations < 200 && c.valid && !this->WithinDistance(c) && !this->TimeUp(); ++move)
    {
      Candidate best = c;
      std::vector<std::array<int, 2>> tried; // (axis, level)
      for (int f : c.farFaces)
        for (const auto& loop : this->Input.faces[f].loops)
          for (int corner : loop)
            for (int axis = 0; axis < 3; ++axis)
            {
              const int level = this->Ranks.corner[corner][axis];
              const AxisRuns& runs = c.partition.axis[axis];
              const int r = runs.run[level];
              const int last = (r + 1 < static_cast<int>(runs.start.size()) ? runs.start[r + 1] : this->Levels(axis)) - 1;
              if (runs.start[r] == last || std::find(tried.begin(), tried.end(), std::array<int, 2>{ axis, level }) != tried.end())
                continue; // a plane of its own: nothing to move towards
              tried.push_back({ axis, level });
              for (double step : { 0.5, 0.25, 1.0 })
              {
                Partition moved = c.partition;
                double& x = moved.axis[axis].x[r];
                x += step * (this->Plane(axis, level) - x);
                Candidate trial = this->Evaluate(c.name, moved);
                ++evaluations;
                if (trial.valid && trial.distance.estimate < best.distance.estimate)
                  best = std::move(trial);
              }
            }
      if (best.distance.estimate >= c.distance.estimate)
        break;
      c = std::move(best);
    }
    return c;
  }

  // Merges on two or three axes at once can close a diagonal gap that no guard of one axis sees (two corners
  // meet, an edge touches a face): the corners that collapsed, or the surface's first self-intersection.
  // The two corners, one of each triangle, nearest to each other in the merged polycube (distinct ones).
  static std::pair<int, int> NearestCorners(const Polycube& q, const std::vector<int>& a, const std::vector<int>& b)
  {
    std::pair<int, int> best{ -1, -1 };
    double nearest = INFINITY;
    for (int i : a)
      for (int j : b)
      {
        if (i == j)
          continue;
        const Vec3 d = q.corners[i].position - q.corners[j].position;
        if (Dot(d, d) < nearest)
        {
          nearest = Dot(d, d);
          best = { std::min(i, j), std::max(i, j) };
        }
      }
    return best;
  }

  // While the candidate collapses or touches itself: split, on one of the axes where the two corners of the
  // contact were merged, their run at its widest gap between them (the axis whose gap is widest: the least
  // aligned split). Up to as many repairs as there are levels.
  Candidate Repaired(Candidate c) const
  {
    const int most = this->Levels(0) + this->Levels(1) + this->Levels(2);
    for (int repair = 0; !c.valid && repair < most && !this->TimeUp(); ++repair)
    {
      const auto [i, j] = c.contact;
      if (i < 0)
        return c; // nothing to split on
      int bestAxis = -1, bestLevel = -1;
      double widest = -1;
      for (int a = 0; a < 3; ++a)
      {
        int li = this->Ranks.corner[i][a], lj = this->Ranks.corner[j][a];
        if (li == lj || c.partition.axis[a].run[li] != c.partition.axis[a].run[lj])
          continue; // not merged on this axis
        if (li > lj)
          std::swap(li, lj);
        for (int l = li; l < lj; ++l)
        {
          const double gap = this->Plane(a, l + 1) - this->Plane(a, l);
          if (gap > widest)
          {
            widest = gap;
            bestAxis = a;
            bestLevel = l;
          }
        }
      }
      if (bestAxis < 0)
        return c;
      std::vector<int> starts = c.partition.axis[bestAxis].start;
      starts.insert(std::upper_bound(starts.begin(), starts.end(), bestLevel), bestLevel + 1);
      Partition split = c.partition;
      split.axis[bestAxis] = this->RunsFromStarts(bestAxis, starts);
      c = this->Evaluate(c.name, split);
    }
    return c;
  }

  StepReport Report(const Candidate& c, const std::string& what) const
  {
    StepReport r;
    r.step = c.name;
    r.alignments = c.merged;
    r.patches = c.patches;
    r.hausdorff = c.distance.estimate;
    r.accepted = this->WithinDistance(c);
    r.validation = !c.valid ? Message(what, "; ", c.invalid)
      : r.accepted         ? what
                           : Message(what, "; farther than ", this->Percent(this->Options.maxDistance), "% of the diagonal");
    r.status = "exact (dynamic programme)";
    r.proven = true;
    return r;
  }

  const Polycube& Input;
  const PlaneMergeOptions& Options;
  const std::function<void(double, const std::string&)>& Progress;
  Clock::time_point Start;
  const PlaneRanks Ranks;
  std::vector<int> InputTriangleFace; // per triangle of InputSurface: its face
  const SurfaceMesh InputSurface;
  double Diagonal = 0.0;
  double ErrorBound = 0.0;
  std::vector<char> GapAllowed[3];
  std::vector<int> GuardBelow[3];
};

} // namespace

AlignmentResult MergePlanes(const Polycube& input, const std::vector<CandidatePair>* candidates,
  const std::vector<PlaneGuard>* guards, const PlaneMergeOptions& options,
  const std::function<void(double, const std::string&)>& progress)
{
  CheckParameter("MaxDistance", options.maxDistance, DistanceRange::value);
  CheckParameter("time limit (seconds)", options.timeLimitSeconds, AlignmentRange::timeLimitSeconds);
  return PlaneMerger(input, candidates, guards, options, progress).Run();
}

} // namespace polycube
