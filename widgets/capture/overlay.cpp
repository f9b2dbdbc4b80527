#include "capture/overlay.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cl::gui {

void resampleLinear(const std::vector<double>& tx, const std::vector<double>& y, double tShift,
                    const std::vector<double>& tq, std::vector<double>& out) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.assign(tq.size(), nan);
  const std::size_t n = std::min(tx.size(), y.size());
  if (n == 0) return;
  std::size_t j = 0;  // tx[j] + shift <= t < tx[j + 1] + shift, advanced monotonically
  for (std::size_t k = 0; k < tq.size(); ++k) {
    const double t = tq[k] - tShift;
    if (t < tx.front() || t > tx[n - 1]) continue;
    while (j + 1 < n && tx[j + 1] <= t) ++j;
    if (j + 1 >= n || tx[j + 1] == tx[j]) {
      out[k] = y[j];
      continue;
    }
    const double w = (t - tx[j]) / (tx[j + 1] - tx[j]);
    out[k] = y[j] + w * (y[j + 1] - y[j]);
  }
}

OverlayPtr makeOverlay(const RunOutput& measured, const RunOutputPtr& simulated) {
  if (!simulated) return nullptr;
  const Trace& m = measured.result.trace;
  const Trace& s = simulated->result.trace;
  if (m.size() == 0 || s.size() == 0) return nullptr;
  auto ov = std::make_shared<Overlay>();
  ov->simulated = simulated;
  // Aligned at the first sample of each record.
  const double shift = m.t.front() - s.t.front();
  resampleLinear(s.t, s.epsRealSigned, shift, m.t, ov->epsSigned);
  for (int a = 0; a < std::min(m.naxes, s.naxes); ++a) resampleLinear(s.t, s.err[a], shift, m.t, ov->err[a]);
  ov->residual.resize(m.size());
  double ss = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const double r = m.epsRealSigned[k] - ov->epsSigned[k];
    ov->residual[k] = r;
    if (std::isnan(r)) continue;
    ++ov->overlapSamples;
    ss += r * r;
    ov->residualPeak = std::max(ov->residualPeak, std::fabs(r));
  }
  if (ov->overlapSamples > 0) ov->residualRms = std::sqrt(ss / static_cast<double>(ov->overlapSamples));
  return ov;
}

}  // namespace cl::gui
