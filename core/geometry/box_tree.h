// A bounding-volume hierarchy over the pieces of a curve, in path order.
//
// Pieces (polyline segments, Bezier pieces of a spline, parts of a composite)
// are grouped by their position along the path: a node covers a contiguous run
// of pieces and stores a box that surely contains all of them. A toolpath is
// continuous, so a run of k pieces is never wider than its arc length and the
// tree is tight without any spatial sorting; it builds in O(n).
//
// The query is a branch-and-bound: a node is opened only if its box is closer to
// the query point than the best distance found so far. Boxes are stored as floats
// rounded outwards (half the memory of doubles), so the bound stays a bound.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/curve.h"

namespace cl::geo::detail {

class BoxTree {
 public:
  // Builds over items 0..n-1; box(i, lo, hi) gives item i's box in doubles.
  // `leafSize` items share one leaf.
  template <class BoxFn>
  void build(std::size_t n, std::uint32_t leafSize, BoxFn&& box) {
    nodes_.clear();
    leafSize_ = leafSize < 1 ? 1 : leafSize;
    if (n == 0) return;
    nodes_.reserve(2 * (n / leafSize_ + 1));
    buildRange(0, static_cast<std::uint32_t>(n), box);
  }

  bool empty() const { return nodes_.empty(); }
  std::size_t memoryBytes() const { return nodes_.capacity() * sizeof(Node); }

  // Box of everything (false when empty).
  bool rootBox(Vec3& lo, Vec3& hi) const;

  // Calls visit(i, radius) for the items of every leaf whose box is closer to q
  // than `radius`, nearest leaves first; visit may lower `radius`.
  template <class Visit>
  void query(const Vec3& q, double& radius, Visit&& visit) const {
    if (nodes_.empty()) return;
    struct Entry {
      std::uint32_t node;
      double d2;
    };
    Entry stack[128];
    int top = 0;
    double d0 = boxDist2(nodes_[0], q);
    if (!(d0 < radius * radius)) return;
    stack[top++] = {0, d0};
    while (top > 0) {
      Entry e = stack[--top];
      if (!(e.d2 < radius * radius)) continue;
      const Node& n = nodes_[e.node];
      if (n.right == 0) {
        for (std::uint32_t i = n.first; i < n.first + n.count; ++i) visit(i, radius);
        continue;
      }
      std::uint32_t l = e.node + 1, r = n.right;
      double dl = boxDist2(nodes_[l], q), dr = boxDist2(nodes_[r], q);
      // Push the farther child first so the nearer one is opened first.
      if (dl <= dr) {
        if (dr < radius * radius) stack[top++] = {r, dr};
        if (dl < radius * radius) stack[top++] = {l, dl};
      } else {
        if (dl < radius * radius) stack[top++] = {l, dl};
        if (dr < radius * radius) stack[top++] = {r, dr};
      }
    }
  }

 private:
  struct Node {
    float lo[3], hi[3];
    std::uint32_t first, count;
    std::uint32_t right;  // index of the right child; 0 for a leaf
  };

  static double boxDist2(const Node& n, const Vec3& q) {
    double s = 0.0;
    for (int k = 0; k < 3; ++k) {
      double d = 0.0;
      if (q[k] < n.lo[k]) d = static_cast<double>(n.lo[k]) - q[k];
      else if (q[k] > n.hi[k]) d = q[k] - static_cast<double>(n.hi[k]);
      s += d * d;
    }
    return s;
  }

  static void storeBox(Node& n, const Vec3& lo, const Vec3& hi);

  template <class BoxFn>
  void buildRange(std::uint32_t first, std::uint32_t count, BoxFn& box) {
    std::uint32_t idx = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{});
    Vec3 lo, hi;
    if (count <= leafSize_) {
      lo = Vec3::Constant(INFINITY);
      hi = Vec3::Constant(-INFINITY);
      for (std::uint32_t i = first; i < first + count; ++i) {
        Vec3 l, h;
        box(i, l, h);
        lo = lo.cwiseMin(l);
        hi = hi.cwiseMax(h);
      }
      Node& n = nodes_[idx];
      n.first = first;
      n.count = count;
      n.right = 0;
      storeBox(n, lo, hi);
      return;
    }
    // Split on a multiple of the leaf size so leaves stay full.
    std::uint32_t leaves = (count + leafSize_ - 1) / leafSize_;
    std::uint32_t half = (leaves / 2) * leafSize_;
    buildRange(first, half, box);
    std::uint32_t right = static_cast<std::uint32_t>(nodes_.size());
    buildRange(first + half, count - half, box);
    const Node& ln = nodes_[idx + 1];
    const Node& rn = nodes_[right];
    Node& n = nodes_[idx];
    for (int k = 0; k < 3; ++k) {
      n.lo[k] = std::fmin(ln.lo[k], rn.lo[k]);
      n.hi[k] = std::fmax(ln.hi[k], rn.hi[k]);
    }
    n.first = first;
    n.count = count;
    n.right = right;
  }

  std::vector<Node> nodes_;
  std::uint32_t leafSize_ = 4;
};

}  // namespace cl::geo::detail
