// A sparse LU factorization for the simplex basis, P A Q = L U (L unit lower, U upper triangular): the
// columns ordered by COLAMD (Eigen's ordering), then left-looking elimination column by column (each column
// a sparse triangular solve over the reach of its nonzeros) with threshold partial pivoting. The basis of
// the alignment LPs is a few entries per row, and the vectors the simplex solves with are as sparse (a
// pivot changes a few dozen coordinates out of thousands), so the solves skip every zero instead of
// sweeping the factors as a supernodal LU does.
#pragma once

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace polycube
{
namespace qp
{

// A vector of length n that is mostly zero: its values (zero outside `pattern`) and the indices that may be
// nonzero, each once. Clear() costs the pattern, not n.
struct SparseVector
{
  Eigen::VectorXd values;
  std::vector<int> pattern;
  std::vector<char> listed; // per index: in pattern

  void Resize(int n);
  void Add(int i, double value); // values[i] += value
  void List(int i)               // i may become nonzero
  {
    if (!this->listed[i])
    {
      this->listed[i] = 1;
      this->pattern.push_back(i);
    }
  }
  void Clear();
};

// `v` as a sparse vector: its nonzeros listed.
SparseVector Listed(const Eigen::VectorXd& v);

class SparseLU
{
public:
  // A (n x n) from its rows: rows[r] holds (column, value) pairs. False when A is singular (numerically).
  bool Factor(int n, const std::vector<std::vector<std::pair<int, double>>>& rows);
  long NonZeros() const; // of L and U
  // x := A^-1 x and x := A^-T x: the cost is what the solution touches (the whole factors for dense x).
  void Solve(SparseVector& x) const;
  void SolveTransposed(SparseVector& x) const;

private:
  // Compressed columns of a triangle's off-diagonal entries; its diagonal apart (empty: unit diagonal).
  struct Triangle
  {
    std::vector<int> start, index;
    std::vector<double> value, diagonal;
  };
  // x := T^-1 x for the lower (forward) or upper (backward) triangle T, skipping zeros.
  static void SolveTriangle(const Triangle& t, bool lower, Eigen::VectorXd& x);
  static Triangle Transposed(const Triangle& t, int n);
  // The same on Work (in pivot order, pattern WorkVector.pattern): over the reach of the pattern in T's
  // graph in topological order when it is small, else a sweep.
  void SolveTriangle(const Triangle& t, bool lower) const;
  // The sparse solves' frame: x permuted into Work, the two triangles, back out.
  void SolveSparse(SparseVector& x, bool transposed) const;

  int N = 0;
  std::vector<int> PivotOfRow;  // original row -> its pivot position
  std::vector<int> ColumnAt;    // pivot position -> original column
  std::vector<int> RowAt, PivotPositionOfColumn; // the inverse maps
  Triangle L, U, LT, UT;        // LT, UT: the transposes, for the transposed solves
  mutable SparseVector WorkVector; // in pivot order, zero between solves
  mutable std::vector<int> Mark, Stack, Next, Reach;
  mutable int Visit = 0;
};

} // namespace qp
} // namespace polycube
