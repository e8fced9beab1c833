#include "Solver/Engine/SparseLU.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace polycube
{
namespace qp
{

namespace
{
// A pivot may be smaller than the column's largest candidate by this factor when its row is sparser.
constexpr double kPivotThreshold = 0.1;
// Smaller pivots (relative to the column's largest entry of A) mean a singular basis.
constexpr double kSingularPivot = 1e-11;
// A sparse solve sweeps the whole triangle instead of following the reach from this share of nonzeros on.
constexpr double kSweepShare = 0.05;
} // namespace

void SparseVector::Resize(int n)
{
  this->values = Eigen::VectorXd::Zero(n);
  this->pattern.clear();
  this->listed.assign(n, 0);
}

void SparseVector::Add(int i, double value)
{
  this->List(i);
  this->values[i] += value;
}

SparseVector Listed(const Eigen::VectorXd& v)
{
  SparseVector x;
  x.Resize(static_cast<int>(v.size()));
  for (int i = 0; i < v.size(); ++i)
    if (v[i] != 0.0)
      x.Add(i, v[i]);
  return x;
}

void SparseVector::Clear()
{
  for (const int i : this->pattern)
  {
    this->values[i] = 0.0;
    this->listed[i] = 0;
  }
  this->pattern.clear();
}

bool SparseLU::Factor(int n, const std::vector<std::vector<std::pair<int, double>>>& rows)
{
  this->N = n;
  this->WorkVector.Resize(n);
  this->Mark.assign(n, 0);
  this->Visit = 0;
  // A by columns (duplicates summed), and each row's count (the sparsity the pivot choice prefers).
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<int> rowCount(n, 0);
  for (int r = 0; r < n; ++r)
    for (const auto& [c, v] : rows[r])
    {
      entries.emplace_back(r, c, v);
      ++rowCount[r];
    }
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  this->ColumnAt.assign(n, 0);
  {
    Eigen::COLAMDOrdering<int> ordering;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation;
    ordering(A, permutation);
    for (int c = 0; c < n; ++c)
      this->ColumnAt[permutation.indices()[c]] = c; // column c goes to position indices[c]
  }

  // Left-looking elimination (Gilbert-Peierls): column k of A Q is solved with the k columns of L so far
  // over the reach of its nonzeros; the rows already pivoted give U's column, the others L's, one of them
  // the pivot. L's row indices stay original rows until the end.
  this->PivotOfRow.assign(n, -1);
  Triangle& l = this->L;
  Triangle& u = this->U;
  l = Triangle();
  u = Triangle();
  l.start.push_back(0);
  u.start.push_back(0);
  u.diagonal.assign(n, 0.0);
  std::vector<double> x(n, 0.0);
  std::vector<int> mark(n, -1), reach, stack, next;
  reach.reserve(n);
  for (int k = 0; k < n; ++k)
  {
    const int column = this->ColumnAt[k];
    // The reach of the column's rows in L's graph (row i -> the rows of L's column PivotOfRow[i]), in
    // topological order: depth first, each row appended after its successors, then reversed.
    reach.clear();
    double largestOfA = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, column); it; ++it)
    {
      largestOfA = std::max(largestOfA, std::abs(it.value()));
      const int seed = static_cast<int>(it.row());
      if (mark[seed] == k)
        continue;
      mark[seed] = k;
      stack.assign(1, seed);
      next.assign(1, 0);
      while (!stack.empty())
      {
        const int i = stack.back();
        const int j = this->PivotOfRow[i];
        bool descended = false;
        if (j >= 0)
          for (int& p = next.back(); l.start[j] + p < l.start[j + 1]; ++p)
          {
            const int child = l.index[l.start[j] + p];
            if (mark[child] != k)
            {
              mark[child] = k;
              ++p;
              stack.push_back(child);
              next.push_back(0);
              descended = true;
              break;
            }
          }
        if (!descended)
        {
          reach.push_back(i);
          stack.pop_back();
          next.pop_back();
        }
      }
    }
    std::reverse(reach.begin(), reach.end());
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, column); it; ++it)
      x[it.row()] = it.value();
    for (const int i : reach)
    {
      const int j = this->PivotOfRow[i];
      if (j < 0 || x[i] == 0.0)
        continue;
      for (int p = l.start[j]; p < l.start[j + 1]; ++p)
        x[l.index[p]] -= l.value[p] * x[i];
    }
    // The pivot: among the rows not pivoted yet, the sparsest of those within kPivotThreshold of the
    // largest.
    double largest = 0.0;
    for (const int i : reach)
      if (this->PivotOfRow[i] < 0)
        largest = std::max(largest, std::abs(x[i]));
    if (!(largest > kSingularPivot * std::max(1.0, largestOfA)))
      return false;
    int pivot = -1;
    for (const int i : reach)
      if (this->PivotOfRow[i] < 0 && std::abs(x[i]) >= kPivotThreshold * largest &&
        (pivot < 0 || rowCount[i] < rowCount[pivot] ||
          (rowCount[i] == rowCount[pivot] && (std::abs(x[i]) > std::abs(x[pivot]) ||
            (std::abs(x[i]) == std::abs(x[pivot]) && i < pivot)))))
        pivot = i;
    const double pivotValue = x[pivot];
    for (const int i : reach)
    {
      if (x[i] != 0.0 && i != pivot)
      {
        if (this->PivotOfRow[i] >= 0)
        {
          u.index.push_back(this->PivotOfRow[i]);
          u.value.push_back(x[i]);
        }
        else
        {
          l.index.push_back(i);
          l.value.push_back(x[i] / pivotValue);
        }
      }
      x[i] = 0.0;
    }
    u.diagonal[k] = pivotValue;
    this->PivotOfRow[pivot] = k;
    l.start.push_back(static_cast<int>(l.index.size()));
    u.start.push_back(static_cast<int>(u.index.size()));
  }
  for (int& i : l.index)
    i = this->PivotOfRow[i];
  this->RowAt.assign(n, 0);
  this->PivotPositionOfColumn.assign(n, 0);
  for (int i = 0; i < n; ++i)
    this->RowAt[this->PivotOfRow[i]] = i;
  for (int k = 0; k < n; ++k)
    this->PivotPositionOfColumn[this->ColumnAt[k]] = k;
  this->LT = Transposed(l, n);
  this->UT = Transposed(u, n);
  this->UT.diagonal = u.diagonal;
  return true;
}

long SparseLU::NonZeros() const
{
  return static_cast<long>(this->L.index.size() + this->U.index.size()) + this->N;
}

SparseLU::Triangle SparseLU::Transposed(const Triangle& t, int n)
{
  Triangle result;
  result.start.assign(n + 1, 0);
  for (const int i : t.index)
    ++result.start[i + 1];
  for (int i = 0; i < n; ++i)
    result.start[i + 1] += result.start[i];
  result.index.resize(t.index.size());
  result.value.resize(t.value.size());
  std::vector<int> fill(result.start.begin(), result.start.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int p = t.start[j]; p < t.start[j + 1]; ++p)
    {
      const int at = fill[t.index[p]]++;
      result.index[at] = j;
      result.value[at] = t.value[p];
    }
  return result;
}

void SparseLU::SolveTriangle(const Triangle& t, bool lower, Eigen::VectorXd& x)
{
  const int n = static_cast<int>(x.size());
  const bool unit = t.diagonal.empty();
  for (int step = 0; step < n; ++step)
  {
    const int j = lower ? step : n - 1 - step;
    if (x[j] == 0.0)
      continue;
    if (!unit)
      x[j] /= t.diagonal[j];
    const double xj = x[j];
    for (int p = t.start[j]; p < t.start[j + 1]; ++p)
      x[t.index[p]] -= t.value[p] * xj;
  }
}

void SparseLU::SolveTriangle(const Triangle& t, bool lower) const
{
  SparseVector& x = this->WorkVector;
  const int n = this->N;
  const bool unit = t.diagonal.empty();
  if (static_cast<double>(x.pattern.size()) > kSweepShare * n)
  {
    SolveTriangle(t, lower, x.values);
    for (int j = 0; j < n; ++j)
      if (x.values[j] != 0.0)
        x.List(j);
    return;
  }
  // Depth first from each nonzero (j -> the rows of column j), each node appended after its successors:
  // Reach reversed is a topological order.
  if (++this->Visit == 0)
  {
    std::fill(this->Mark.begin(), this->Mark.end(), 0);
    this->Visit = 1;
  }
  this->Reach.clear();
  for (const int seed : x.pattern)
  {
    if (this->Mark[seed] == this->Visit)
      continue;
    this->Mark[seed] = this->Visit;
    this->Stack.assign(1, seed);
    this->Next.assign(1, t.start[seed]);
    while (!this->Stack.empty())
    {
      const int j = this->Stack.back();
      int& p = this->Next.back();
      while (p < t.start[j + 1] && this->Mark[t.index[p]] == this->Visit)
        ++p;
      if (p < t.start[j + 1])
      {
        const int child = t.index[p++];
        this->Mark[child] = this->Visit;
        this->Stack.push_back(child);
        this->Next.push_back(t.start[child]);
      }
      else
      {
        this->Reach.push_back(j);
        this->Stack.pop_back();
        this->Next.pop_back();
      }
    }
  }
  for (auto it = this->Reach.rbegin(); it != this->Reach.rend(); ++it)
  {
    const int j = *it;
    x.List(j);
    if (x.values[j] == 0.0)
      continue;
    if (!unit)
      x.values[j] /= t.diagonal[j];
    const double xj = x.values[j];
    for (int p = t.start[j]; p < t.start[j + 1]; ++p)
      x.values[t.index[p]] -= t.value[p] * xj;
  }
}

void SparseLU::SolveSparse(SparseVector& x, bool transposed) const
{
  SparseVector& y = this->WorkVector;
  for (const int i : x.pattern)
  {
    const int at = transposed ? this->PivotPositionOfColumn[i] : this->PivotOfRow[i];
    y.values[at] = x.values[i];
    y.List(at);
  }
  x.Clear();
  if (transposed)
  {
    this->SolveTriangle(this->UT, true);
    this->SolveTriangle(this->LT, false);
  }
  else
  {
    this->SolveTriangle(this->L, true);
    this->SolveTriangle(this->U, false);
  }
  for (const int k : y.pattern)
  {
    const int i = transposed ? this->RowAt[k] : this->ColumnAt[k];
    if (y.values[k] != 0.0)
      x.Add(i, y.values[k]);
  }
  y.Clear();
}

void SparseLU::Solve(SparseVector& x) const
{
  this->SolveSparse(x, false);
}

void SparseLU::SolveTransposed(SparseVector& x) const
{
  this->SolveSparse(x, true);
}

} // namespace qp
} // namespace polycube
