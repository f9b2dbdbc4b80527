#include "analysis/ballbar.h"

#include "util/format.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cl::analysis {

namespace {

constexpr double kPi = std::numbers::pi;

double sgn(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

std::string upper(const std::string& s) {
  std::string u = s;
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

// One sample as the model sees it: position, direction cosines about the nominal
// centre, angle, and the angles travelled since the last reversal of each axis.
struct Sample {
  double x, y, c, s, a, phiP, phiQ;
};

// The columns of the design matrix X of the smooth model of dr (docs/ballbar.md,
// "Diagnosis") for a sample (c, s) = (cos theta, sin theta) in direction d (+1 ccw,
// -1 cw). The columns that stay the same in every fit come first, so that their
// Gram matrix is formed once; then the two backlash columns (their steps are spread
// by the gaps of the previous fit); then the cyclic ones (once the periods are known).
struct Layout {
  static constexpr int kRadius = 0;      // 1
  static constexpr int kSquareness = 1;  // sin 2theta, does not reverse
  static constexpr int kScale = 2;       // cos 2theta, does not reverse
  static constexpr int kLateralP = 3;    // d/2 |cos|
  static constexpr int kLateralQ = 4;    // d/2 |sin|
  static constexpr int kServo = 5;       // d sin 2theta, reverses (two directions only)
  bool servo = false;
  int ndir = 1;
  int centre(int run) const { return kServo + (servo ? 1 : 0) + 2 * run; }  // cos, sin per direction (set-up)
  int nFixed() const { return centre(ndir); }
  int backlashP() const { return nFixed(); }      // d/2 sgn(sin) cos: the first axis trails by b/2
  int backlashQ() const { return nFixed() + 1; }  // -d/2 sgn(cos) sin
  int cyclic() const { return nFixed() + 2; }
};

// Backlash gaps of the previous fit (mm, 0 = an instant step). After a reversal the
// drive must travel the gap b before the table follows: while the drive has gone
// R (1 - cos phi) < b since the reversal (phi the angle travelled since), the table
// stands, and the step of b is spread over those first degrees.
struct Gaps {
  double bP = 0, bQ = 0, R = 1;
  double phiP0 = 0, phiQ0 = 0;  // angle the drive needs to cross each gap
  void set(double p, double q) {
    bP = p;
    bQ = q;
    phiP0 = bP > 0 ? std::acos(std::max(-1.0, 1 - bP / R)) : 0;
    phiQ0 = bQ > 0 ? std::acos(std::max(-1.0, 1 - bQ / R)) : 0;
  }
  double stepFraction(double phi, double b, double phi0) const {
    if (!(b > 0) || phi >= phi0) return 1.0;
    return std::min(1.0, R * (1 - std::cos(phi)) / b);
  }
};

// Gram entries, one row at a time: row a is column a (over the rows where it can be
// nonzero) times the columns before it, one matrix-vector product that reads column
// a once for all its pairs. For tall, thin X (some 10^5 rows, at most 17 columns)
// this beats a matrix product, which spends more time packing X than multiplying.
// rows[j] is the row range where column j can be nonzero (the centre columns of a
// direction are zero outside its rows).
struct RowRange {
  Eigen::Index lo = 0, hi = 0;
};

void gramRows(const Eigen::MatrixXd& X, const std::vector<RowRange>& rows, int from, int to, int K,
              Eigen::MatrixXd& G) {
  for (int a = from; a < to; ++a) {
    const int m = std::min(a + 1, K);
    const Eigen::Index lo = rows[a].lo, hi = rows[a].hi;
    if (hi <= lo) {
      G.row(a).head(m).setZero();
    } else {
      G.row(a).head(m).noalias() = X.col(a).segment(lo, hi - lo).transpose() * X.block(lo, 0, hi - lo, m);
    }
    for (int b = 0; b < m; ++b) G(b, a) = G(a, b);
  }
}

// Least squares of y on the first K columns of X; Gff is the Gram matrix of the
// first nf (fixed) columns, formed once by the caller.
Eigen::VectorXd solveNormal(const Eigen::MatrixXd& X, const std::vector<RowRange>& rows, int nf, int K,
                            const Eigen::MatrixXd& Gff, const Eigen::VectorXd& y) {
  Eigen::MatrixXd AtA(K, K);
  AtA.topLeftCorner(nf, nf) = Gff;
  gramRows(X, rows, nf, K, K, AtA);
  const Eigen::VectorXd Atb = X.leftCols(K).transpose() * y;
  return AtA.ldlt().solve(Atb);
}

// Cyclic error along one axis: dr = A sin(2 pi x / L + phase) w(theta), w = cos
// (first axis) or sin (second). The residual is binned along x; the period with the
// largest explained sum of squares wins (scan on a log grid, then golden section).
struct CyclicFit {
  double amplitude = 0, period = 0, alpha = 0, beta = 0;
};

class CyclicBins {
 public:
  CyclicBins(double lo, double hi, int nb) : lo_(lo), w_((hi - lo) / nb), W_(nb, 0.0), Z_(nb, 0.0) {
    if (!(w_ > 0)) w_ = 1;
  }
  void add(double x, double weight, double res) {
    int b = static_cast<int>((x - lo_) / w_);
    b = std::clamp(b, 0, static_cast<int>(W_.size()) - 1);
    W_[b] += weight * weight;
    Z_[b] += weight * res;
  }
  double binWidth() const { return w_; }
  // Least-squares amplitude for one period; returns the explained sum of squares.
  double fit(double L, double& alpha, double& beta) const {
    const double om = 2 * kPi / L;
    // Two interleaved rotations (even and odd bins, each stepping two bins), so the
    // loop is not one chain of dependent products; written out as real arithmetic
    // (std::complex's product checks for NaN on every step).
    const double c2 = std::cos(2 * om * w_), s2 = std::sin(2 * om * w_);
    double C0 = std::cos(om * (lo_ + 0.5 * w_)), S0 = std::sin(om * (lo_ + 0.5 * w_));
    double C1 = std::cos(om * (lo_ + 1.5 * w_)), S1 = std::sin(om * (lo_ + 1.5 * w_));
    double ss = 0, sc = 0, cc = 0, zs = 0, zc = 0;
    double ss1 = 0, sc1 = 0, cc1 = 0, zs1 = 0, zc1 = 0;
    const std::size_t n = W_.size(), n2 = n & ~std::size_t{1};
    for (std::size_t b = 0; b < n2; b += 2) {
      ss += W_[b] * S0 * S0;
      sc += W_[b] * S0 * C0;
      cc += W_[b] * C0 * C0;
      zs += Z_[b] * S0;
      zc += Z_[b] * C0;
      ss1 += W_[b + 1] * S1 * S1;
      sc1 += W_[b + 1] * S1 * C1;
      cc1 += W_[b + 1] * C1 * C1;
      zs1 += Z_[b + 1] * S1;
      zc1 += Z_[b + 1] * C1;
      const double t0 = C0 * c2 - S0 * s2, t1 = C1 * c2 - S1 * s2;
      S0 = S0 * c2 + C0 * s2;
      S1 = S1 * c2 + C1 * s2;
      C0 = t0;
      C1 = t1;
      if ((b & 254) == 254) {
        // Keep them on the unit circle (rounding would drift over 2048 steps).
        const double g0 = 1 / std::sqrt(C0 * C0 + S0 * S0), g1 = 1 / std::sqrt(C1 * C1 + S1 * S1);
        C0 *= g0;
        S0 *= g0;
        C1 *= g1;
        S1 *= g1;
      }
    }
    if (n2 < n) {
      ss += W_[n2] * S0 * S0;
      sc += W_[n2] * S0 * C0;
      cc += W_[n2] * C0 * C0;
      zs += Z_[n2] * S0;
      zc += Z_[n2] * C0;
    }
    ss += ss1;
    sc += sc1;
    cc += cc1;
    zs += zs1;
    zc += zc1;
    const double det = ss * cc - sc * sc;
    if (!(det > 1e-300)) {
      alpha = beta = 0;
      return 0;
    }
    alpha = (cc * zs - sc * zc) / det;
    beta = (ss * zc - sc * zs) / det;
    return alpha * zs + beta * zc;
  }

 private:
  double lo_, w_;
  std::vector<double> W_, Z_;
};

CyclicFit bestPeriod(const CyclicBins& bins, double Lmin, double Lmax) {
  CyclicFit best;
  if (!(Lmax > Lmin)) return best;
  const int nScan = 200;
  const double ratio = std::pow(Lmax / Lmin, 1.0 / (nScan - 1));
  double bestE = -1, a, b;
  int bestI = 0;
  for (int i = 0; i < nScan; ++i) {
    const double L = Lmin * std::pow(ratio, i);
    const double e = bins.fit(L, a, b);
    if (e > bestE) {
      bestE = e;
      bestI = i;
    }
  }
  // Golden section between the neighbours of the best grid period.
  double lo = Lmin * std::pow(ratio, std::max(0, bestI - 1)), hi = Lmin * std::pow(ratio, std::min(nScan - 1, bestI + 1));
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = bins.fit(x1, a, b), f2 = bins.fit(x2, a, b);
  for (int it = 0; it < 40; ++it) {
    if (f1 > f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = bins.fit(x1, a, b);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = bins.fit(x2, a, b);
    }
  }
  best.period = 0.5 * (lo + hi);
  bins.fit(best.period, best.alpha, best.beta);
  best.amplitude = std::hypot(best.alpha, best.beta);
  return best;
}

// Angle swept by a sequence of angles in [0, 360) degrees, unwrapped, absolute.
double sweptFromAngles(const std::vector<double>& deg) {
  double swept = 0;
  for (std::size_t i = 1; i < deg.size(); ++i) {
    double d = deg[i] - deg[i - 1];
    if (d > 180) d -= 360;
    if (d < -180) d += 360;
    swept += d;
  }
  return std::fabs(swept);
}

}  // namespace

const Diagnosis* BallbarReport::find(const std::string& key) const {
  for (const Diagnosis& d : diagnostics)
    if (d.key == key) return &d;
  return nullptr;
}

std::vector<const Diagnosis*> BallbarReport::ranked() const {
  std::vector<const Diagnosis*> out;
  for (const Diagnosis& d : diagnostics) out.push_back(&d);
  // By share, to a resolution of 1e-6 um: contributions below it are ties kept in
  // the fixed order, so rounding noise (a "0" of 1e-12 against one of 1e-13) does not
  // reorder the table.
  auto level = [](const Diagnosis* d) { return std::round(d->pvUm * 1e6); };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Diagnosis* a, const Diagnosis* b) { return level(a) > level(b); });
  return out;
}

double sweptAngleDeg(const Circle2& c, const double* p, const double* q, std::size_t n) {
  if (n == 0) return 0;
  double swept = 0, prev = std::atan2(q[0] - c.cy, p[0] - c.cx);
  for (std::size_t i = 1; i < n; ++i) {
    const double a = std::atan2(q[i] - c.cy, p[i] - c.cx);
    double d = a - prev;
    if (d > kPi) d -= 2 * kPi;
    if (d < -kPi) d += 2 * kPi;
    swept += d;
    prev = a;
  }
  return std::fabs(swept) * 180 / kPi;
}

BallbarReport analyseBallbar(const Circle2& nominal, const std::vector<BallbarRunInput>& runs,
                             const BallbarSettings& st) {
  if (!(nominal.r > 0)) throw std::invalid_argument("ballbar: the nominal radius must be > 0");
  if (runs.empty() || runs.size() > 2) throw std::invalid_argument("ballbar: needs one or two directions");
  BallbarReport rep;
  rep.nominal = nominal;
  const double R = nominal.r;
  std::size_t total = 0;
  for (const BallbarRunInput& r : runs) {
    if (r.n < 8) throw std::invalid_argument("ballbar: a direction has fewer than 8 samples");
    total += r.n;
  }

  // Figures of each direction (ISO 230-4 G, F about the nominal circle, MZC).
  for (const BallbarRunInput& r : runs) {
    BallbarRunFigures f;
    f.direction = r.direction;
    f.data = ballbar(nominal, r.p, r.q, r.n);
    f.minZone = minZoneCircle(r.p, r.q, r.n, f.data.fig.lsq.cx, f.data.fig.lsq.cy);
    f.coverageDeg = sweptFromAngles(f.data.angleDeg);
    rep.runs.push_back(std::move(f));
  }

  // Both directions: G(b) about their common least-squares circle, H at equal angle.
  {
    std::vector<double> P, Q;
    P.reserve(total);
    Q.reserve(total);
    for (const BallbarRunInput& r : runs) {
      P.insert(P.end(), r.p, r.p + r.n);
      Q.insert(Q.end(), r.q, r.q + r.n);
    }
    auto c = fitCircle(P.data(), Q.data(), total);
    rep.lsqBoth = c ? *c : nominal;
    double lo = INFINITY, hi = -INFINITY;
    constexpr int kBins = 3600;  // 0.1 degree
    std::vector<double> sum[2], cnt[2];
    for (std::size_t ri = 0; ri < runs.size(); ++ri) {
      sum[ri].assign(kBins, 0.0);
      cnt[ri].assign(kBins, 0.0);
      const BallbarRunInput& r = runs[ri];
      for (std::size_t i = 0; i < r.n; ++i) {
        const double dp = r.p[i] - rep.lsqBoth.cx, dq = r.q[i] - rep.lsqBoth.cy;
        const double rad = std::sqrt(dp * dp + dq * dq);
        lo = std::min(lo, rad);
        hi = std::max(hi, rad);
        // Binned by the angle about the nominal centre (computed once, with the
        // figures): it differs from the angle about the LSQ centre by |offset| / R,
        // some 1e-5 rad, far below the 0.1 deg bins.
        const int b = std::min(kBins - 1, static_cast<int>(rep.runs[ri].data.angleDeg[i] * (kBins / 360.0)));
        sum[ri][b] += rad;
        cnt[ri][b] += 1;
      }
    }
    rep.Gb = hi - lo;
    if (runs.size() == 2)
      for (int b = 0; b < kBins; ++b)
        if (cnt[0][b] > 0 && cnt[1][b] > 0)
          rep.H = std::max(rep.H, std::fabs(sum[0][b] / cnt[0][b] - sum[1][b] / cnt[1][b]));
  }

  // Diagnosis: least squares of dr (about the nominal circle) on the smooth model.
  // Every sample of both directions is a row of X (run ri from off[ri]); the angle
  // comes from the figures above (one atan2 per sample).
  Layout lay;
  lay.ndir = static_cast<int>(runs.size());
  lay.servo = runs.size() == 2 && runs[0].direction != runs[1].direction;
  std::vector<std::size_t> off(runs.size() + 1, 0);
  for (std::size_t ri = 0; ri < runs.size(); ++ri) off[ri + 1] = off[ri] + runs[ri].n;
  double pLo = INFINITY, pHi = -INFINITY, qLo = INFINITY, qHi = -INFINITY;
  std::vector<Sample> smp(total);
  Eigen::VectorXd dev(static_cast<Eigen::Index>(total));
  const int nf = lay.nFixed();
  Eigen::MatrixXd X(static_cast<Eigen::Index>(total), nf + 2 + 4);
  for (std::size_t ri = 0; ri < runs.size(); ++ri) {
    const BallbarRunInput& r = runs[ri];
    const BallbarData& bd = rep.runs[ri].data;
    const double d = r.direction;
    for (std::size_t i = 0; i < r.n; ++i) {
      const std::size_t k = off[ri] + i;
      const auto row = static_cast<Eigen::Index>(k);
      Sample& q = smp[k];
      const double dp = r.p[i] - nominal.cx, dq = r.q[i] - nominal.cy;
      const double rad = bd.deviation[i] + R;
      q.x = r.p[i];
      q.y = r.q[i];
      q.c = dp / rad;
      q.s = dq / rad;
      q.a = bd.angleDeg[i] * (kPi / 180);
      pLo = std::min(pLo, q.x);
      pHi = std::max(pHi, q.x);
      qLo = std::min(qLo, q.y);
      qHi = std::max(qHi, q.y);
      // Travelled since angle 0 (mod pi: the first axis reverses at 0 and 180 deg) and
      // since 90 deg (the second axis, at 90 and 270 deg).
      const double t0 = r.direction > 0 ? q.a : 2 * kPi - q.a;
      const double t90 = r.direction > 0 ? q.a - kPi / 2 : 2 * kPi + kPi / 2 - q.a;
      q.phiP = t0 >= kPi ? t0 - kPi : t0;
      double p90 = t90 < 0 ? t90 + 2 * kPi : t90;
      while (p90 >= kPi) p90 -= kPi;
      q.phiQ = p90;
      dev[row] = bd.deviation[i];
      const double c = q.c, s = q.s;
      X(row, Layout::kRadius) = 1.0;
      X(row, Layout::kSquareness) = 2 * c * s;
      X(row, Layout::kScale) = c * c - s * s;
      X(row, Layout::kLateralP) = 0.5 * d * std::fabs(c);
      X(row, Layout::kLateralQ) = 0.5 * d * std::fabs(s);
      if (lay.servo) X(row, Layout::kServo) = 2 * d * c * s;
      for (int rr = 0; rr < lay.ndir; ++rr) {
        X(row, lay.centre(rr)) = rr == static_cast<int>(ri) ? c : 0.0;
        X(row, lay.centre(rr) + 1) = rr == static_cast<int>(ri) ? s : 0.0;
      }
    }
  }
  std::vector<RowRange> rows(static_cast<std::size_t>(X.cols()), RowRange{0, X.rows()});
  for (int rr = 0; rr < lay.ndir; ++rr)
    for (int j = 0; j < 2; ++j)
      rows[static_cast<std::size_t>(lay.centre(rr) + j)] = {static_cast<Eigen::Index>(off[rr]),
                                                            static_cast<Eigen::Index>(off[rr + 1])};
  Eigen::MatrixXd Gff(nf, nf);
  gramRows(X, rows, 0, nf, nf, Gff);
  Gaps gaps;
  gaps.R = R;
  Eigen::VectorXd res;
  auto fillBacklash = [&] {
    for (std::size_t ri = 0; ri < runs.size(); ++ri) {
      const double d = runs[ri].direction;
      for (std::size_t k = off[ri]; k < off[ri + 1]; ++k) {
        const Sample& q = smp[k];
        const auto row = static_cast<Eigen::Index>(k);
        X(row, lay.backlashP()) = d * sgn(q.s) * q.c * (gaps.stepFraction(q.phiP, gaps.bP, gaps.phiP0) - 0.5);
        X(row, lay.backlashQ()) = -d * sgn(q.c) * q.s * (gaps.stepFraction(q.phiQ, gaps.bQ, gaps.phiQ0) - 0.5);
      }
    }
  };
  {
    // Again with the backlash steps spread by the gaps found (the final fit below
    // spreads them by the gaps of this one).
    fillBacklash();
    Eigen::VectorXd c0 = solveNormal(X, rows, nf, nf + 2, Gff, dev);
    gaps.set(c0[lay.backlashP()], c0[lay.backlashQ()]);
    fillBacklash();
    c0 = solveNormal(X, rows, nf, nf + 2, Gff, dev);
    res = dev - X.leftCols(nf + 2) * c0;
    gaps.set(c0[lay.backlashP()], c0[lay.backlashQ()]);
    fillBacklash();
  }

  // Cyclic error: the period of each axis from what the smooth model leaves (the
  // first axis, then the second on what the first leaves), then one joint fit.
  const int nb = 2048;
  const double Lmax = st.maxCyclicPeriodMm > 0 ? st.maxCyclicPeriodMm : R / 4;
  auto scan = [&](bool first, double lo, double hi) {
    CyclicBins bins(lo, hi, nb);
    for (std::size_t k = 0; k < total; ++k) {
      const Sample& q = smp[k];
      bins.add(first ? q.x : q.y, first ? q.c : q.s, res[static_cast<Eigen::Index>(k)]);
    }
    return bestPeriod(bins, std::max(st.minCyclicPeriodMm, 8 * bins.binWidth()), Lmax);
  };
  // The cyclic columns of one axis at period L: w sin, w cos of 2 pi x / L.
  int K = nf + 2;
  // Consecutive samples are close along the axis, so sin and cos of the phase are
  // carried from one sample to the next by the rotation of the phase step (its sine
  // and cosine from their Taylor series, exact to rounding below 0.1 rad); every 64th
  // sample, and after a larger step, they are evaluated afresh, so the carried values
  // stay within a few 1e-15 of sin and cos at a sixth of the cost.
  auto addCyclic = [&](bool first, double L) {
    const double om = 2 * kPi / L;
    double sn = 0, cs = 1, prev = 0;
    for (std::size_t k = 0; k < total; ++k) {
      const Sample& q = smp[k];
      const double ph = om * (first ? q.x : q.y);
      const double d = ph - prev;
      if ((k & 63) == 0 || !(std::fabs(d) < 0.1)) {
        sn = std::sin(ph);
        cs = std::cos(ph);
      } else {
        const double d2 = d * d;
        const double sd = d * (1 - d2 / 6 * (1 - d2 / 20 * (1 - d2 / 42 * (1 - d2 / 72))));
        const double cd = 1 - d2 / 2 * (1 - d2 / 12 * (1 - d2 / 30 * (1 - d2 / 56 * (1 - d2 / 90))));
        const double s1 = sn * cd + cs * sd;
        cs = cs * cd - sn * sd;
        sn = s1;
      }
      prev = ph;
      const double w = first ? q.c : q.s;
      X(static_cast<Eigen::Index>(k), K) = w * sn;
      X(static_cast<Eigen::Index>(k), K + 1) = w * cs;
    }
    K += 2;
  };
  const CyclicFit scanP = scan(true, pLo, pHi);
  if (scanP.period > 0) {
    addCyclic(true, scanP.period);
    res.noalias() -= X.middleCols(K - 2, 2) * Eigen::Vector2d(scanP.alpha, scanP.beta);
  }
  const CyclicFit scanQ = scan(false, qLo, qHi);
  if (scanQ.period > 0) addCyclic(false, scanQ.period);
  const Eigen::VectorXd coef = solveNormal(X, rows, nf, K, Gff, dev);
  res = dev - X.leftCols(K) * coef;
  CyclicFit cycP, cycQ;
  {
    int j = lay.cyclic();
    if (scanP.period > 0) {
      cycP.period = scanP.period;
      cycP.amplitude = std::hypot(coef[j], coef[j + 1]);
      j += 2;
    }
    if (scanQ.period > 0) {
      cycQ.period = scanQ.period;
      cycQ.amplitude = std::hypot(coef[j], coef[j + 1]);
    }
  }

  // Reversal spikes: the peak of what is left after each reversal.
  const double feedRad = st.feed > 0 ? st.feed * 0.2 / R : 0;  // 0.2 s of travel, rad
  const double window = st.spikeWindowDeg > 0 ? st.spikeWindowDeg * kPi / 180 : std::max(2 * kPi / 180, feedRad);
  double spikeSum[2] = {0, 0};
  int spikeCount[2] = {0, 0};
  double sq = 0, rlo = INFINITY, rhi = -INFINITY;
  for (std::size_t ri = 0; ri < runs.size(); ++ri) {
    const BallbarRunInput& r = runs[ri];
    // First axis reverses at 0 and 180 deg, the second at 90 and 270.
    double peak[4] = {0, 0, 0, 0};
    bool seen[4] = {false, false, false, false};
    for (std::size_t k = off[ri]; k < off[ri + 1]; ++k) {
      const double e = res[static_cast<Eigen::Index>(k)];
      sq += e * e;
      rlo = std::min(rlo, e);
      rhi = std::max(rhi, e);
      const double a = smp[k].a;
      for (int j = 0; j < 4; ++j) {
        // Angle travelled since reversal j (j * 90 deg), in the direction of travel.
        double since = r.direction > 0 ? a - j * kPi / 2 : j * kPi / 2 - a;
        if (since < 0) since += 2 * kPi;
        if (since <= window) {
          seen[j] = true;
          peak[j] = std::max(peak[j], std::fabs(e));
        }
      }
    }
    for (int j = 0; j < 4; ++j)
      if (seen[j]) {
        spikeSum[j % 2] += peak[j];
        ++spikeCount[j % 2];
      }
  }
  const double resRms = std::sqrt(sq / static_cast<double>(total));

  // Values, each in its own unit, and what it adds to G(b).
  const double Gb = rep.Gb;
  auto add = [&](std::string key, std::string label, double value, std::string unit, double pvMm) {
    Diagnosis d;
    d.key = std::move(key);
    d.label = std::move(label);
    d.value = value;
    d.unit = std::move(unit);
    d.pvUm = pvMm * 1000;
    d.shareOfG = Gb > 0 ? pvMm / Gb : 0;
    rep.diagnostics.push_back(std::move(d));
  };
  const std::string& A = st.axes[0];
  const std::string& B = st.axes[1];
  const std::string UA = upper(A), UB = upper(B);
  add("backlash_" + A + "_um", "Backlash " + UA, coef[lay.backlashP()] * 1000, "um", std::fabs(coef[lay.backlashP()]));
  add("backlash_" + B + "_um", "Backlash " + UB, coef[lay.backlashQ()] * 1000, "um", std::fabs(coef[lay.backlashQ()]));
  const double spA = spikeCount[0] ? spikeSum[0] / spikeCount[0] : 0;
  const double spB = spikeCount[1] ? spikeSum[1] / spikeCount[1] : 0;
  add("reversal_spike_" + A + "_um", "Reversal spike " + UA, spA * 1000, "um", spA);
  add("reversal_spike_" + B + "_um", "Reversal spike " + UB, spB * 1000, "um", spB);
  add("lateral_play_" + A + "_um", "Lateral play " + UA, coef[Layout::kLateralP] * 1000, "um", 0.5 * std::fabs(coef[Layout::kLateralP]));
  add("lateral_play_" + B + "_um", "Lateral play " + UB, coef[Layout::kLateralQ] * 1000, "um", 0.5 * std::fabs(coef[Layout::kLateralQ]));
  add("cyclic_" + A + "_um", "Cyclic error " + UA, cycP.amplitude * 1000, "um", 2 * cycP.amplitude);
  add("cyclic_" + A + "_period_mm", "Cyclic period " + UA, cycP.period, "mm", 0);
  add("cyclic_" + B + "_um", "Cyclic error " + UB, cycQ.amplitude * 1000, "um", 2 * cycQ.amplitude);
  add("cyclic_" + B + "_period_mm", "Cyclic period " + UB, cycQ.period, "mm", 0);
  const double servoA = lay.servo ? coef[Layout::kServo] : 0;
  add("servo_mismatch_ms", "Servo mismatch (" + UA + " lags " + UB + ")",
      st.feed > 0 ? 2 * servoA / st.feed * 1000 : 0, "ms", 2 * std::fabs(servoA));
  add("squareness_um_per_m", "Squareness " + UA + UB, 2 * coef[Layout::kSquareness] / R * 1e6, "um/m",
      2 * std::fabs(coef[Layout::kSquareness]));
  add("scale_mismatch_ppm", "Scale mismatch " + UA + " - " + UB, 2 * coef[Layout::kScale] / R * 1e6, "ppm",
      2 * std::fabs(coef[Layout::kScale]));
  add("radius_error_um", "Radius error", coef[Layout::kRadius] * 1000, "um", 0);  // does not enter G
  rep.diagnostics.back().pvUm = 0;

  rep.fit.residualRmsUm = resRms * 1000;
  rep.fit.residualPvUm = (rhi - rlo) * 1000;
  // The model explains dr when what is left is small against G(b) (and above the
  // floor of a clean run, 0.05 um rms).
  if (resRms > 0.15 * Gb && resRms > 5e-5) {
    rep.fit.poor = true;
    rep.fit.note = "the model leaves " + formatSignificant(resRms * 1000, 3) + " um rms of " +
                   formatSignificant(Gb * 1000, 3) +
                   " um G(b) unexplained: dr is not made of the diagnosed errors, the numbers are not reliable";
  }
  return rep;
}

}  // namespace cl::analysis
