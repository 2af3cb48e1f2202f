// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the bounding-box tree, built by median splits along the longest axis.
#include "BoundingVolumeHierarchy.h"

#include <algorithm>
#include <numeric>

namespace springblend
{

namespace
{
constexpr int LeafSize = 4;
}

BoundingVolumeHierarchy::BoundingVolumeHierarchy(std::vector<Box> boxes)
  : Boxes(std::move(boxes))
{
  Order.resize(Boxes.size());
  std::iota(Order.begin(), Order.end(), 0);
  if (!Boxes.empty())
  {
    Nodes.reserve(2 * Boxes.size() / LeafSize + 2);
    Build(0, static_cast<int>(Boxes.size()));
  }
}

int BoundingVolumeHierarchy::Build(int begin, int end)
{
  const int index = static_cast<int>(Nodes.size());
  Nodes.emplace_back();
  Box bounds, centers;
  for (int i = begin; i < end; ++i)
  {
    bounds.Grow(Boxes[Order[i]]);
    centers.Grow(0.5 * (Boxes[Order[i]].Min + Boxes[Order[i]].Max));
  }
  Nodes[index].Bounds = bounds;
  if (end - begin <= LeafSize)
  {
    Nodes[index].Begin = begin;
    Nodes[index].End = end;
    return index;
  }
  int axis = 0;
  (centers.Max - centers.Min).maxCoeff(&axis);
  const int middle = (begin + end) / 2;
  std::nth_element(Order.begin() + begin, Order.begin() + middle, Order.begin() + end,
    [&](int a, int b)
    { return Boxes[a].Min[axis] + Boxes[a].Max[axis] < Boxes[b].Min[axis] + Boxes[b].Max[axis]; });
  const int left = Build(begin, middle);
  const int right = Build(middle, end);
  Nodes[index].Left = left;
  Nodes[index].Right = right;
  return index;
}

} // namespace springblend
