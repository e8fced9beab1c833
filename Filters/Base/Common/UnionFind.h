// Disjoint sets over 0..n-1 (path halving): faces that are one plane, cells that move as one plane, the
// corners of cells around a point. Union(a, b) makes b's root the root of both, so the representative
// depends only on the order of the calls (deterministic).
#pragma once

#include <numeric>
#include <vector>

namespace polycube
{

class UnionFind
{
public:
  explicit UnionFind(size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }

  int Find(int x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }

  void Union(int a, int b) { this->Parent[this->Find(a)] = this->Find(b); }

private:
  std::vector<int> Parent;
};

} // namespace polycube
