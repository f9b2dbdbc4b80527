#include "gcode/chain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <unordered_map>

namespace cl::gcode {

void reverseMove(Program& p, Move& m) {
  std::swap(m.from, m.to);
  if (m.kind == MoveKind::Arc) {
    m.ccw = !m.ccw;
    m.sweep = -m.sweep;
    int n = m.plane == Plane::XY ? 2 : m.plane == Plane::ZX ? 1 : 0;
    m.center[n] = m.from[n];  // the centre sits at the height of the start
  } else if (m.kind == MoveKind::Spline) {
    Spline& s = p.splines[m.spline];
    std::reverse(s.points.begin(), s.points.end());
    std::reverse(s.weights.begin(), s.weights.end());
    double a = s.knots.front(), b = s.knots.back();
    std::reverse(s.knots.begin(), s.knots.end());
    for (double& k : s.knots) k = a + b - k;
  }
}

namespace {

using Cell = std::array<long long, 3>;
struct CellHash {
  std::size_t operator()(const Cell& c) const {
    std::size_t h = 1469598103934665603ull;
    for (long long v : c) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

class EndGrid {
 public:
  EndGrid(double cell) : cell_(cell) {}
  Cell cellOf(const Vec3& q) const { return {index(q.x()), index(q.y()), index(q.z())}; }
  // The cell index, clamped to +-2^60 (a drawing's 1e61 mm over a 1e-6 mm cell does not
  // fit a long long; converting it was undefined). The clamp is monotonic, so ends
  // within tol of each other still land in the same or neighbouring cells, and the
  // distance test below decides.
  static long long clampIndex(double v) {
    constexpr double kMax = 1152921504606846976.0;  // 2^60
    if (!(v > -kMax)) return -(1LL << 60);
    if (!(v < kMax)) return 1LL << 60;
    return static_cast<long long>(v);
  }
  long long index(double x) const { return clampIndex(std::floor(x / cell_)); }
  void add(const Vec3& q, int id) { cells_[cellOf(q)].push_back(id); }
  // The closest end (id) within tol of q whose piece is unused, or -1.
  template <class Pt, class Used>
  int nearest(const Vec3& q, double tol, const Pt& pointOf, const Used& used) const {
    Cell c = cellOf(q);
    int best = -1;
    double bestD = 0.0;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(Cell{c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells_.end()) continue;
          for (int id : it->second) {
            if (used(id / 2)) continue;
            double d = (pointOf(id) - q).norm();
            if (d > tol) continue;
            if (best < 0 || d < bestD || (d == bestD && id < best)) {  // ties: file order
              bestD = d;
              best = id;
            }
          }
        }
    return best;
  }

 private:
  double cell_;
  std::unordered_map<Cell, std::vector<int>, CellHash> cells_;
};

}  // namespace

Program chainPieces(const Program& in, const std::vector<PieceSpan>& pieces, double tol) {
  Program out;
  out.files = in.files;
  out.warnings = in.warnings;
  out.splines = in.splines;
  int n = static_cast<int>(pieces.size());
  auto startOf = [&](int i) { return in.moves[pieces[static_cast<std::size_t>(i)].first].from; };
  auto endOf = [&](int i) {
    const PieceSpan& s = pieces[static_cast<std::size_t>(i)];
    return in.moves[s.first + s.count - 1].to;
  };
  auto pointOf = [&](int id) { return id % 2 == 0 ? startOf(id / 2) : endOf(id / 2); };
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  auto isUsed = [&](int i) { return used[static_cast<std::size_t>(i)] != 0; };
  EndGrid grid(std::max(tol, 1e-12));
  for (int i = 0; i < n; ++i) {
    grid.add(startOf(i), 2 * i);
    grid.add(endOf(i), 2 * i + 1);
  }
  bool haveEnd = false;
  Vec3 lastEnd = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    if (isUsed(i)) continue;
    used[static_cast<std::size_t>(i)] = 1;
    std::deque<std::pair<int, bool>> chain{{i, false}};
    Vec3 head = startOf(i), tail = endOf(i);
    auto closed = [&] { return (head - tail).norm() <= tol; };
    while (!closed()) {
      int e = grid.nearest(tail, tol, pointOf, isUsed);
      if (e < 0) break;
      int p = e / 2;
      used[static_cast<std::size_t>(p)] = 1;
      bool rev = e % 2 == 1;  // its end touches our tail: run it backwards
      chain.emplace_back(p, rev);
      tail = rev ? startOf(p) : endOf(p);
    }
    while (!closed()) {
      int e = grid.nearest(head, tol, pointOf, isUsed);
      if (e < 0) break;
      int p = e / 2;
      used[static_cast<std::size_t>(p)] = 1;
      bool rev = e % 2 == 0;  // its start touches our head: run it backwards
      chain.emplace_front(p, rev);
      head = rev ? endOf(p) : startOf(p);
    }
    bool firstMove = true;
    for (const auto& [p, rev] : chain) {
      const PieceSpan& s = pieces[static_cast<std::size_t>(p)];
      for (std::size_t k = 0; k < s.count; ++k) {
        Move m = in.moves[rev ? s.first + s.count - 1 - k : s.first + k];
        if (rev) reverseMove(out, m);
        if (firstMove) {
          if (haveEnd && (m.from - lastEnd).norm() > 0) {
            Move r;
            r.kind = MoveKind::Rapid;
            r.line = m.line;
            r.from = lastEnd;
            r.to = m.from;
            out.moves.push_back(r);
          }
          firstMove = false;
        } else if (m.kind == MoveKind::Line) {
          m.from = lastEnd;  // snap straight pieces onto the previous end
        }
        out.moves.push_back(m);
        lastEnd = m.to;
        haveEnd = true;
      }
    }
  }
  return out;
}

}  // namespace cl::gcode
