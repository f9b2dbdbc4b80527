#include "sim/reference_stage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/error.h"

namespace cl::sim {

motion::InterpolatorSettings interpolatorSettings(const Scenario& s) {
  // The typed feed block (scenario.h FeedParams, bound to feedDesc()): no key or
  // choice spelled a second time here.
  const FeedParams f = s.feedParams();
  motion::InterpolatorSettings st;
  st.feed = f.rate;
  st.rapidFeed = f.rapid;
  st.limits.profile = f.profile;
  st.limits.accel = f.accel;
  st.limits.jerk = f.jerk;
  st.mode = f.interpolation;
  st.chordTolerance = f.chordTolerance;
  st.cornerStopDeg = f.cornerStopDeg;
  return st;
}

namespace {

// Settle samples as a count; a value too large to count is refused by the run
// budget (sim/run_budget.h) before anything is allocated.
std::size_t settleCount(double settleTime, double T) {
  const double n = std::round(settleTime / T);
  return n >= 0 && n < 1e18 ? static_cast<std::size_t>(n) : static_cast<std::size_t>(1e18);
}

}  // namespace

void ReferenceStage::plan(const Scenario& s, const geo::Curve& path) {
  path_ = &path;
  const auto* seg = path.segments();
  segments_ = seg && !seg->empty() ? seg : nullptr;
  T_ = s.T();
  try {
    stream_.emplace(path, interpolatorSettings(s), T_);
  } catch (const std::invalid_argument& e) {
    throw InputError({}, std::string("feed: ") + e.what());
  }
  length_ = stream_->length();
  nSettle_ = settleCount(s.simParams().settleTime, T_);
  knots_.clear();
  haveKnots_ = false;
  maxChord_ = 0;
}

void ReferenceStage::setKnots(std::vector<motion::Knot> knots, const geo::Curve& path, double T,
                              std::size_t settleSamples) {
  if (knots.empty()) throw InputError({}, "the reference has no samples");
  path_ = &path;
  const auto* seg = path.segments();
  segments_ = seg && !seg->empty() ? seg : nullptr;
  stream_.reset();
  knots_ = std::move(knots);
  haveKnots_ = true;
  T_ = T;
  length_ = path.length();
  nSettle_ = settleSamples;
  maxChord_ = 0;
  for (std::size_t k = 1; k < knots_.size(); ++k) {
    const double ds = knots_[k].s - knots_[k - 1].s;
    maxChord_ = std::max(maxChord_, std::max(knots_[k].kappa, knots_[k - 1].kappa) * ds * ds / 8.0);
  }
}

double ReferenceStage::estimatedSamples() const {
  const double knots = haveKnots_ ? static_cast<double>(knots_.size()) : stream_ ? stream_->estimatedSize() : 0.0;
  return knots + static_cast<double>(nSettle_);
}

double ReferenceStage::duration() const {
  if (haveKnots_) return knots_.back().t;
  return stream_ ? stream_->duration() : 0.0;
}

bool ReferenceStage::countedAt(double u) const {
  if (!segments_) return true;
  // At a joint the knot belongs to the piece it is travelling into.
  const std::size_t i =
      std::min(segments_->size() - 1, static_cast<std::size_t>(std::max(0.0, std::floor(u))));
  return (*segments_)[i].kind != geo::SegmentInfo::Kind::Rapid;
}

void ReferenceStage::restart() {
  k_ = 0;
  settled_ = 0;
  knotsDone_ = false;
  if (!haveKnots_ && stream_) {
    stream_->restart();
    if (recording_) {
      knots_.clear();
      knots_.reserve(static_cast<std::size_t>(stream_->estimatedSize()));  // the run budget bounds it
    }
  }
}

bool ReferenceStage::next(RefSample& out) {
  if (!knotsDone_) {
    const motion::Knot* kn = nullptr;
    if (haveKnots_) {
      if (k_ < knots_.size()) kn = &knots_[k_];
    } else if (stream_ && stream_->next(cur_)) {
      if (recording_) knots_.push_back(cur_);
      kn = &cur_;
    }
    if (kn) {
      if (k_ == 0) first_ = *kn;
      ++k_;
      out.knot = kn;
      out.settling = false;
      out.counted = countedAt(kn->u);
      return true;
    }
    knotsDone_ = true;
    // The last knot stays the reference while the run settles.
    last_ = haveKnots_ ? knots_.back() : cur_;
    if (!haveKnots_) {
      maxChord_ = stream_ ? stream_->maxChordError() : 0.0;
      if (recording_ && !knots_.empty()) haveKnots_ = true;  // later passes read them back
    }
  }
  if (k_ == 0 || settled_ >= nSettle_) return false;
  ++settled_;
  out.knot = &last_;
  out.settling = true;
  out.counted = countedAt(last_.u);
  return true;
}

}  // namespace cl::sim
