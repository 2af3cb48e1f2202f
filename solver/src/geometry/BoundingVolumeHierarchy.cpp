// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the bounding-box tree, built by median splits along the longest axis.
#include "geometry/BoundingVolumeHierarchy.h"

#include <algorithm>
#include <numeric>

namespace springblend
{

namespace
{
/// Triangles per leaf: a few, so that a query tests few primitives past its last box.
constexpr int LeafSize = 4;
}

BoundingVolumeHierarchy::BoundingVolumeHierarchy(std::vector<Box> boxes)
  : Boxes(std::move(boxes))
{
  Primitives.resize(Boxes.size());
  std::iota(Primitives.begin(), Primitives.end(), 0);
  if (!Boxes.empty())
  {
    Tree.reserve(2 * Boxes.size() / LeafSize + 2);
    Build(0, static_cast<int>(Boxes.size()));
  }
}

int BoundingVolumeHierarchy::Build(int begin, int end)
{
  const int index = static_cast<int>(Tree.size());
  Tree.emplace_back();
  Box bounds, centers;
  for (int i = begin; i < end; ++i)
  {
    bounds.Grow(Boxes[Primitives[i]]);
    centers.Grow(0.5 * (Boxes[Primitives[i]].Min + Boxes[Primitives[i]].Max));
  }
  Tree[index].Bounds = bounds;
  Tree[index].Begin = begin;
  Tree[index].End = end;
  if (end - begin <= LeafSize)
  {
    return index;
  }
  int axis = 0;
  (centers.Max - centers.Min).maxCoeff(&axis);
  const int middle = (begin + end) / 2;
  std::nth_element(Primitives.begin() + begin, Primitives.begin() + middle,
    Primitives.begin() + end,
    [&](int a, int b)
    { return Boxes[a].Min[axis] + Boxes[a].Max[axis] < Boxes[b].Min[axis] + Boxes[b].Max[axis]; });
  const int left = Build(begin, middle);
  const int right = Build(middle, end);
  Tree[index].Left = left;
  Tree[index].Right = right;
  return index;
}

std::vector<std::pair<int, int>> BoundingVolumeHierarchy::Tasks(size_t count) const
{
  // Level by level from the root, as SelfPairs and Pairs descend: a node's pairs become its
  // children's and those across them, a pair of nodes' the pairs of the larger one's children
  // with the other; a pair whose boxes do not overlap has none.
  std::vector<std::pair<int, int>> tasks{ { 0, -1 } };
  while (tasks.size() < count)
  {
    std::vector<std::pair<int, int>> next;
    bool split = false;
    for (const auto& [m, n] : tasks)
    {
      const Node& a = Tree[m];
      if (n < 0)
      {
        if (a.Left < 0)
        {
          next.push_back({ m, -1 });
          continue;
        }
        next.insert(next.end(), { { a.Left, -1 }, { a.Right, -1 }, { a.Left, a.Right } });
        split = true;
        continue;
      }
      const Node& b = Tree[n];
      if (!a.Bounds.Overlaps(b.Bounds))
      {
        split = true;
        continue;
      }
      if (a.Left < 0 && b.Left < 0)
      {
        next.push_back({ m, n });
      }
      else if (b.Left < 0 || (a.Left >= 0 && a.End - a.Begin >= b.End - b.Begin))
      {
        next.insert(next.end(), { { a.Left, n }, { a.Right, n } });
        split = true;
      }
      else
      {
        next.insert(next.end(), { { m, b.Left }, { m, b.Right } });
        split = true;
      }
    }
    tasks.swap(next);
    if (!split)
    {
      break;
    }
  }
  return tasks;
}

} // namespace springblend
