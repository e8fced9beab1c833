#include "Alignment/AlignmentModel.h"

#include "Common/Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace polycube
{

std::array<int, 3> IntegerDirection(const Vec3& d)
{
  const double largest = std::max({ std::abs(d[0]), std::abs(d[1]), std::abs(d[2]) });
  std::array<int, 3> r{ 0, 0, 0 };
  if (largest == 0)
    return r;
  for (int k = 0; k < 3; ++k)
    r[k] = d[k] == 0.0 ? 0 : static_cast<int>(std::lround(8.0 * d[k] / largest));
  return r;
}

namespace
{
// The nearest integer; 0 beyond the solver's integer range (llround is undefined there; the start is checked
// against the model like any other).
long long NearestInteger(double v)
{
  return std::llround(std::abs(v) <= qp::kMaxIntegerBound ? v : 0.0);
}
} // namespace

std::vector<std::array<long long, 3>> RoundInOrder(const Polycube& pc)
{
  std::vector<std::array<long long, 3>> rounded(pc.corners.size());
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<double> values;
    for (const auto& c : pc.corners)
      values.push_back(c.position[axis]);
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    std::vector<long long> to(values.size());
    for (size_t i = 0; i < values.size(); ++i)
    {
      to[i] = NearestInteger(values[i]);
      if (i > 0)
        to[i] = std::max(to[i], to[i - 1] + 1);
    }
    for (size_t c = 0; c < pc.corners.size(); ++c)
      rounded[c][axis] =
        to[std::lower_bound(values.begin(), values.end(), pc.corners[c].position[axis]) - values.begin()];
  }
  return rounded;
}

namespace
{
// 4.2.4: a plane through the mid-point of a and b, normal to their (integer-rounded) direction; a stays on
// its side, b on the other, strictly. Returns the two rows' indices.
std::vector<int> AddHalfSpaceRows(qp::Model& model, const Polycube& pc, const std::vector<std::array<int, 3>>& var,
  int a, int b, const std::string& name)
{
  const Vec3& va = pc.corners[a].position;
  const Vec3& vb = pc.corners[b].position;
  const std::array<int, 3> d = IntegerDirection(vb - va);
  const Vec3 mid = 0.5 * (va + vb);
  const double offset = d[0] * mid[0] + d[1] * mid[1] + d[2] * mid[2];
  std::vector<std::pair<int, double>> ta, tb;
  for (int k = 0; k < 3; ++k)
    if (d[k] != 0)
    {
      ta.push_back({ var[a][k], static_cast<double>(d[k]) });
      tb.push_back({ var[b][k], static_cast<double>(d[k]) });
    }
  std::vector<int> rows{ static_cast<int>(model.rows.size()), static_cast<int>(model.rows.size()) + 1 };
  model.AddStrictRow(name + "_a", ta, true, offset);
  model.AddStrictRow(name + "_b", tb, false, offset);
  return rows;
}
} // namespace

const std::vector<long long>* AlignmentModel::Start() const
{
  for (const auto& s : this->starts)
    if (this->model.FirstViolation(s).empty())
      return &s;
  return nullptr;
}

AlignmentModel BuildAlignmentModel(const AlignmentModelInput& in)
{
  const Polycube& pc = *in.current;
  const std::vector<Vec3>& target = *in.target;
  if (target.size() != pc.corners.size())
    throw InputError("the input positions and the polycube have different numbers of corners");
  if (!(in.alpha >= 0) || !(in.beta >= 0) || !std::isfinite(in.alpha) || !std::isfinite(in.beta))
    throw InputError(Message("Alpha and Beta must be finite and >= 0; got ", in.alpha, " and ", in.beta));
  AlignmentModel m;
  qp::Model& model = m.model;
  static const char* axisName[3] = { "x", "y", "z" };
  using Terms = std::vector<std::pair<int, double>>;
  const int n = static_cast<int>(pc.corners.size());
  std::vector<std::array<long long, 3>> nearest(n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      nearest[i][k] = NearestInteger(pc.corners[i].position[k]);
  const std::vector<std::array<long long, 3>> rounded[2] = { nearest, RoundInOrder(pc) };
  m.starts.assign(2, {});
  auto startAt = [&](int corner, int axis) {
    for (int r = 0; r < 2; ++r)
      m.starts[r].push_back(rounded[r][corner][axis]);
  };
  m.cornerVariable.resize(n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
    {
      m.cornerVariable[i][k] = model.AddVariable(std::string(axisName[k]) + std::to_string(i));
      startAt(i, k);
    }
  auto var = [&](int corner, int axis) { return m.cornerVariable[corner][axis]; };
  auto equal = [&](const std::string& name, int a, int b) {
    if (a != b)
      model.AddRow(name, Terms{ { a, 1.0 }, { b, -1.0 } }, qp::Sense::Equal, 0.0);
  };

  // Shape: against the input polycube.
  if (in.alpha > 0)
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        model.AddTarget(var(i, k), in.alpha, target[i][k]);

  // 4.2.1 collinearity and 4.2.2 length >= 1 in the current direction.
  for (size_t e = 0; e < pc.edges.size(); ++e)
  {
    const PolycubeEdge& edge = pc.edges[e];
    const int a = edge.corners[0], b = edge.corners[1];
    for (int k = 0; k < 3; ++k)
      if (k != edge.axis)
        equal("collinear_e" + std::to_string(e) + "_" + axisName[k], var(a, k), var(b, k));
    const double sign = pc.corners[b].position[edge.axis] > pc.corners[a].position[edge.axis] ? 1.0 : -1.0;
    model.AddRow("length_e" + std::to_string(e), Terms{ { var(b, edge.axis), sign }, { var(a, edge.axis), -sign } },
      qp::Sense::GreaterEqual, 1.0);
  }
  // Every corner of a face (holes included) on the face's plane.
  for (size_t f = 0; f < pc.faces.size() && in.facePlaneRows; ++f)
  {
    const int axis = LabelAxis(pc.faces[f].label);
    const int first = pc.faces[f].loops[0][0];
    for (const auto& loop : pc.faces[f].loops)
      for (int c : loop)
        if (c != first)
          equal("plane_f" + std::to_string(f) + "_c" + std::to_string(c), var(c, axis), var(first, axis));
  }
  // 4.2.3 pairs level on an axis stay level; alignments kept so far stay.
  const std::vector<CandidatePair>& pairs = *in.pairs;
  for (size_t p = 0; p < pairs.size(); ++p)
  {
    const CandidatePair& pair = pairs[p];
    if (pair.state != PairState::Attract && pair.state != PairState::Aligned && pair.state != PairState::NotChosen)
      continue;
    for (int k = 0; k < 3; ++k)
      if ((pair.alignedAxes >> k) & 1)
        equal("aligned_p" + std::to_string(p) + "_" + axisName[k], var(pair.a, k), var(pair.b, k));
  }
  if (in.kept)
    for (size_t k = 0; k < in.kept->size(); ++k)
    {
      const KeptAlignment& a = (*in.kept)[k];
      equal("kept_k" + std::to_string(k) + "_" + axisName[a.axis], var(a.a, a.axis), var(a.b, a.axis));
    }
  // Attraction (E_align) and 4.2.4 half-space rows, for the enabled attempts.
  m.pairRows.assign(pairs.size(), {});
  for (size_t p = 0; p < pairs.size(); ++p)
  {
    const CandidatePair& pair = pairs[p];
    if (pair.state != PairState::Attract || (p < in.attemptEnabled.size() && !in.attemptEnabled[p]))
      continue;
    if (in.beta > 0)
      model.AddPair(var(pair.a, pair.axis), var(pair.b, pair.axis), in.beta);
    m.pairRows[p] = AddHalfSpaceRows(model, pc, m.cornerVariable, pair.a, pair.b, "halfspace_p" + std::to_string(p));
  }
  if (in.guards)
    for (size_t g = 0; g < in.guards->size(); ++g)
      AddHalfSpaceRows(model, pc, m.cornerVariable, (*in.guards)[g].first, (*in.guards)[g].second,
        "guard_g" + std::to_string(g));
  // 4.2.5 dummies: the dummy vertex on its face's plane and on the extended edge's line, edge >= 1.
  if (in.dummies)
    for (size_t d = 0; d < in.dummies->size(); ++d)
    {
      const DummyVertex& dummy = (*in.dummies)[d];
      const std::string id = std::to_string(d);
      std::array<int, 3> dv;
      const int faceCorner = pc.faces[dummy.face].loops[0][0];
      for (int k = 0; k < 3; ++k)
      {
        dv[k] = model.AddVariable(std::string("d") + axisName[k] + id);
        startAt(k == dummy.axis ? faceCorner : dummy.corner, k);
      }
      equal("dummy" + id + "_on_f" + std::to_string(dummy.face), dv[dummy.axis], var(faceCorner, dummy.axis));
      for (int k = 0; k < 3; ++k)
        if (k != dummy.axis)
          equal("dummy" + id + "_line_" + axisName[k], dv[k], var(dummy.corner, k));
      model.AddRow("dummy" + id + "_length",
        Terms{ { dv[dummy.axis], static_cast<double>(dummy.sign) }, { var(dummy.corner, dummy.axis), -static_cast<double>(dummy.sign) } },
        qp::Sense::GreaterEqual, 1.0);
    }
  m.pairOfRow.assign(model.rows.size(), -1);
  for (size_t p = 0; p < m.pairRows.size(); ++p)
    for (int row : m.pairRows[p])
      m.pairOfRow[row] = static_cast<int>(p);
  return m;
}

AlignmentModel RelaxToRows(AlignmentModel m, const std::vector<std::string>& named)
{
  std::vector<qp::Row> rows;
  std::vector<int> pairOfRow;
  for (std::vector<int>& ofPair : m.pairRows)
    ofPair.clear();
  for (size_t r = 0; r < m.model.rows.size(); ++r)
  {
    qp::Row& row = m.model.rows[r];
    const int pair = m.pairOfRow[r];
    if (row.sense != qp::Sense::Equal && pair < 0 && !std::binary_search(named.begin(), named.end(), row.name))
      continue;
    if (pair >= 0)
      m.pairRows[pair].push_back(static_cast<int>(rows.size()));
    pairOfRow.push_back(pair);
    rows.push_back(std::move(row));
  }
  m.model.rows = std::move(rows);
  m.pairOfRow = std::move(pairOfRow);
  return m;
}

} // namespace polycube
