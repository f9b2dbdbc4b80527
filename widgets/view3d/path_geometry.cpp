#include "path_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cl::gui::view3d {

namespace {
bool finite3(const std::array<double, 3>& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}
void copyPoints(const std::vector<std::array<double, 3>>& src, std::size_t n,
                std::vector<double>& dst) {
  dst.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    dst[3 * i] = src[i][0];
    dst[3 * i + 1] = src[i][1];
    dst[3 * i + 2] = src[i][2];
  }
}
void grow(Bounds& b, const std::vector<double>& xyz) {
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    for (int k = 0; k < 3; ++k) {
      b[2 * k] = std::min(b[2 * k], xyz[i + k]);
      b[2 * k + 1] = std::max(b[2 * k + 1], xyz[i + k]);
    }
  }
}
}  // namespace

void PathGeometry::setData(const View3DData& data) {
  const std::size_t nA = data.actual.size();
  const bool useNear = data.nearest.size() == nA;
  const bool useErr = data.error.size() == nA;
  std::size_t n = 0;
  while (n < nA && finite3(data.actual[n]) && (!useNear || finite3(data.nearest[n])) &&
         (!useErr || std::isfinite(data.error[n]))) {
    ++n;
  }
  copyPoints(data.actual, n, actual_);
  if (useNear) {
    copyPoints(data.nearest, n, nearest_);
  } else {
    nearest_.clear();
  }
  err_.resize(n);
  errMax_ = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double e = 0.0;
    if (useErr) {
      e = std::abs(data.error[i]);
    } else if (useNear) {
      const double dx = actual_[3 * i] - nearest_[3 * i];
      const double dy = actual_[3 * i + 1] - nearest_[3 * i + 1];
      const double dz = actual_[3 * i + 2] - nearest_[3 * i + 2];
      e = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    err_[i] = e;
    errMax_ = std::max(errMax_, e);
  }
  std::size_t nR = 0;
  while (nR < data.reference.size() && finite3(data.reference[nR])) {
    ++nR;
  }
  copyPoints(data.reference, nR, ref_);
  updateShown();
}

void PathGeometry::setMagnification(double m) {
  mag_ = std::isfinite(m) ? std::clamp(m, 1.0, 10000.0) : 1.0;
  updateShown();
}

void PathGeometry::updateShown() {
  shown_.resize(actual_.size());
  if (nearest_.empty()) {
    std::copy(actual_.begin(), actual_.end(), shown_.begin());
  } else {
    // The error vector actual - nearest drawn M times longer from the path (the same
    // construction as the magnified XY plot).
    for (std::size_t i = 0; i < actual_.size(); ++i) {
      shown_[i] = nearest_[i] + mag_ * (actual_[i] - nearest_[i]);
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  Bounds b{inf, -inf, inf, -inf, inf, -inf};
  grow(b, ref_);
  grow(b, shown_);
  if (!(b[0] <= b[1])) {
    bounds_ = {-1, 1, -1, 1, -1, 1};
    return;
  }
  const double ext = std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4]});
  const double minExt = std::max(0.02 * ext, 1e-3);
  for (int k = 0; k < 3; ++k) {
    if (b[2 * k + 1] - b[2 * k] < minExt) {
      const double c = (b[2 * k] + b[2 * k + 1]) / 2;
      b[2 * k] = c - minExt / 2;
      b[2 * k + 1] = c + minExt / 2;
    }
  }
  bounds_ = b;
}

void PathGeometry::fillInvTol(const std::vector<double>& xyz, const ViewWindow& w,
                              const DecimationSettings& s) {
  const std::size_t n = xyz.size() / 3;
  invTol_.resize(n);
  const double fine = std::max(s.finePx * w.mmPerPixel, 1e-12);
  const auto invFine = static_cast<float>(1.0 / fine);
  const auto invCoarse = static_cast<float>(1.0 / (fine * std::max(s.coarseFactor, 1.0)));
  const double hw = w.halfWidth * s.viewMargin, hh = w.halfHeight * s.viewMargin;
  for (std::size_t i = 0; i < n; ++i) {
    const double qx = xyz[3 * i] - w.center[0];
    const double qy = xyz[3 * i + 1] - w.center[1];
    const double qz = xyz[3 * i + 2] - w.center[2];
    const double sx = qx * w.right[0] + qy * w.right[1] + qz * w.right[2];
    const double sy = qx * w.up[0] + qy * w.up[1] + qz * w.up[2];
    invTol_[i] = (std::abs(sx) <= hw && std::abs(sy) <= hh) ? invFine : invCoarse;
  }
}

void PathGeometry::gather(const std::vector<double>& xyz, const std::vector<double>* value,
                          PolylineOut& out) const {
  out.xyz.clear();
  out.value.clear();
  for (const std::uint32_t i : keep_) {
    const double* p = xyz.data() + 3 * std::size_t{i};
    const std::size_t m = out.xyz.size();
    // Coincident neighbours (a tool standing still) would leave the tube filter
    // without a direction; the later one is dropped.
    if (m >= 3 && out.xyz[m - 3] == p[0] && out.xyz[m - 2] == p[1] && out.xyz[m - 1] == p[2]) {
      continue;
    }
    out.xyz.insert(out.xyz.end(), p, p + 3);
    if (value != nullptr) {
      out.value.push_back((*value)[i]);
    }
  }
}

void PathGeometry::decimate(const ViewWindow& w, const DecimationSettings& s, PolylineOut& ref,
                            PolylineOut& act) {
  ref.xyz.clear();
  ref.value.clear();
  act.xyz.clear();
  act.value.clear();
  if (referencePoints() >= 2) {
    fillInvTol(ref_, w, s);
    decimatePolyline(ref_.data(), invTol_.data(), nullptr, 0.0, referencePoints(), keep_,
                     scratch_);
    gather(ref_, nullptr, ref);
  }
  if (samples() >= 2) {
    fillInvTol(shown_, w, s);
    const double valueTol = s.valueFraction * errMax_;
    decimatePolyline(shown_.data(), invTol_.data(), err_.data(),
                     valueTol > 0 ? 1.0 / valueTol : 0.0, samples(), keep_, scratch_);
    gather(shown_, &err_, act);
  }
}

}  // namespace cl::gui::view3d
