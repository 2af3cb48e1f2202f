// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: an axis-aligned bounding-box tree over primitives (triangles), for the
// broad phases of self-contact and of the self-intersection count: which pairs of boxes
// overlap, in time that grows like n log n (plus the pairs found), not n^2.
#pragma once

#include <Eigen/Core>

#include <omp.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace springblend
{

struct Box
{
  Eigen::Vector3d Min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d Max = Eigen::Vector3d::Constant(-1e300);
  void Grow(const Eigen::Vector3d& point)
  {
    Min = Min.cwiseMin(point);
    Max = Max.cwiseMax(point);
  }
  void Grow(const Box& box)
  {
    Min = Min.cwiseMin(box.Min);
    Max = Max.cwiseMax(box.Max);
  }
  void Inflate(double margin)
  {
    Min.array() -= margin;
    Max.array() += margin;
  }
  bool Overlaps(const Box& other) const
  {
    return (Min.array() <= other.Max.array()).all() && (other.Min.array() <= Max.array()).all();
  }
};

class BoundingVolumeHierarchy
{
public:
  /// A tree over `boxes` (one per primitive, kept by index).
  explicit BoundingVolumeHierarchy(std::vector<Box> boxes);

  /// Calls `visit(i, j)`, i != j, once for every pair of primitives whose boxes overlap.
  template <class Visit>
  void ForEachOverlappingPair(Visit&& visit) const
  {
    ForEachOverlappingPairWhile(
      [&](int i, int j)
      {
        visit(i, j);
        return true;
      });
  }

  /// The same until `visit(i, j)` returns false; returns whether every pair was visited.
  template <class Visit>
  bool ForEachOverlappingPairWhile(Visit&& visit) const
  {
    return Tree.empty() || SelfPairs(0, visit);
  }

  /// The threads a pair search over `primitives` primitives takes: the process's OpenMP
  /// threads from ParallelPrimitives on, else one.
  static int ThreadsFor(Eigen::Index primitives)
  {
    return primitives >= ParallelPrimitives ? std::max(1, omp_get_max_threads()) : 1;
  }

  /// The same on `threads` OpenMP threads: `visit(thread, i, j)`, `thread` the OpenMP
  /// thread's number (each thread's calls one after the other). The top of the tree is cut
  /// into tasks, subtrees and pairs of subtrees whose boxes overlap (TasksPerThread per thread
  /// where the tree has that many), dealt to the threads as they come free.
  template <class Visit>
  void ForEachOverlappingPairOnThreads(int threads, Visit&& visit) const
  {
    if (Tree.empty())
    {
      return;
    }
    const std::vector<std::pair<int, int>> tasks = threads > 1
      ? Tasks(static_cast<size_t>(TasksPerThread * threads))
      : std::vector<std::pair<int, int>>{ { 0, -1 } };
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 1)
    for (int t = 0; t < static_cast<int>(tasks.size()); ++t)
    {
      const int thread = omp_get_thread_num();
      auto on = [&visit, thread](int i, int j)
      {
        visit(thread, i, j);
        return true;
      };
      if (tasks[t].second < 0)
      {
        SelfPairs(tasks[t].first, on);
      }
      else
      {
        Pairs(tasks[t].first, tasks[t].second, on);
      }
    }
  }

  /// The lists a search on threads kept, one per thread, joined into the first (moved out).
  template <class T>
  static std::vector<T> Joined(std::vector<std::vector<T>>& lists)
  {
    std::vector<T> all = std::move(lists.front());
    for (size_t t = 1; t < lists.size(); ++t)
    {
      all.insert(all.end(), lists[t].begin(), lists[t].end());
    }
    return all;
  }

  struct Node
  {
    Box Bounds;
    int Left = -1, Right = -1; ///< children (-1: a leaf)
    int Begin = 0, End = 0;    ///< the node's range of Order (a leaf's: its primitives)
  };
  /// The nodes, the root first; a node's children come after it (so a reverse walk visits
  /// children before parents), and every node's primitives are Order()[Begin, End).
  const std::vector<Node>& Nodes() const
  {
    return Tree;
  }
  const std::vector<int>& Order() const
  {
    return Primitives;
  }

private:
  /// Pair searches run on the process's threads from this many primitives on: below it a
  /// thread's start costs about what it saves, or more (icospheres: bench/README.md).
  static constexpr Eigen::Index ParallelPrimitives = 10000;

  int Build(int begin, int end);
  /// At least `count` tasks where the tree has them: (n, -1) for the pairs within node n,
  /// (m, n) for those across nodes m and n; together every overlapping pair, once.
  std::vector<std::pair<int, int>> Tasks(size_t count) const;
  /// Tasks per thread: the tasks' sizes differ (a subtree's pairs against a pair of distant
  /// subtrees'), so several per thread, dealt as threads come free, even out their loads.
  static constexpr int TasksPerThread = 8;

  template <class Visit>
  bool SelfPairs(int n, Visit& visit) const
  {
    const Node& node = Tree[n];
    if (node.Left < 0)
    {
      for (int a = node.Begin; a < node.End; ++a)
      {
        for (int b = a + 1; b < node.End; ++b)
        {
          if (Boxes[Primitives[a]].Overlaps(Boxes[Primitives[b]]) &&
            !visit(Primitives[a], Primitives[b]))
          {
            return false;
          }
        }
      }
      return true;
    }
    return SelfPairs(node.Left, visit) && SelfPairs(node.Right, visit) &&
      Pairs(node.Left, node.Right, visit);
  }

  template <class Visit>
  bool Pairs(int m, int n, Visit& visit) const
  {
    const Node& a = Tree[m];
    const Node& b = Tree[n];
    if (!a.Bounds.Overlaps(b.Bounds))
    {
      return true;
    }
    if (a.Left < 0 && b.Left < 0)
    {
      for (int i = a.Begin; i < a.End; ++i)
      {
        for (int j = b.Begin; j < b.End; ++j)
        {
          if (Boxes[Primitives[i]].Overlaps(Boxes[Primitives[j]]) &&
            !visit(Primitives[i], Primitives[j]))
          {
            return false;
          }
        }
      }
      return true;
    }
    // Descend into the node with more primitives (a leaf stays whole).
    if (b.Left < 0 || (a.Left >= 0 && a.End - a.Begin >= b.End - b.Begin))
    {
      return Pairs(a.Left, n, visit) && Pairs(a.Right, n, visit);
    }
    return Pairs(m, b.Left, visit) && Pairs(m, b.Right, visit);
  }

  std::vector<Box> Boxes;
  std::vector<int> Primitives; ///< leaf by leaf
  std::vector<Node> Tree;
};

} // namespace springblend
