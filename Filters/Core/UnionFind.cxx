// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/UnionFind.h"

#include <numeric>
#include <utility>

namespace meshseg
{

UnionFind::UnionFind(Index n)
  : Parent(static_cast<size_t>(n))
{
  std::iota(this->Parent.begin(), this->Parent.end(), 0);
}

Index UnionFind::Find(Index x)
{
  while (this->Parent[x] != x)
  {
    this->Parent[x] = this->Parent[this->Parent[x]];
    x = this->Parent[x];
  }
  return x;
}

void UnionFind::Unite(Index a, Index b)
{
  a = this->Find(a);
  b = this->Find(b);
  if (a != b)
  {
    if (b < a)
    {
      std::swap(a, b);
    }
    this->Parent[b] = a;
  }
}

Index NumberPieces(UnionFind& uf, Index n, std::vector<Index>& piece)
{
  piece.assign(static_cast<size_t>(n), -1);
  std::vector<Index> rootPiece(static_cast<size_t>(n), -1);
  Index count = 0;
  for (Index i = 0; i < n; ++i)
  {
    const Index r = uf.Find(i);
    if (rootPiece[r] < 0)
    {
      rootPiece[r] = count++;
    }
    piece[i] = rootPiece[r];
  }
  return count;
}

} // namespace meshseg
