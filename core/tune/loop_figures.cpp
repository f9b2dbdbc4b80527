#include "tune/loop_figures.h"

#include <cmath>

#include "frequency/loop.h"
#include "util/error.h"

namespace cl::tune {

bool marginsAvailable() { return true; }

AxisFigures axisFigures(const Scenario& s, int a) {
  AxisFigures f;
  f.axis = s.axes[a].name;
  {
    try {
      const freq::AxisMargins m = freq::margins(freq::loopModel(s, a));
      f.hasMargins = true;
      f.stable = m.stable;
      f.phaseMarginDeg = m.phase_margin_deg;
      f.gainMarginDb = m.gain_margin_db;
      f.hasKv = std::isfinite(m.kv_per_s);
      f.kvPerS = m.kv_per_s;
    } catch (const InputError&) {
      // No linear model of this axis: the flags stay false.
    }
  }
  return f;
}

std::vector<AxisFigures> axisFigures(const Scenario& s) {
  std::vector<AxisFigures> out;
  for (int a = 0; a < s.naxes(); ++a) out.push_back(axisFigures(s, a));
  return out;
}

std::vector<AxisFigures> FiguresCache::get(const Scenario& s) {
  if (entries_.size() != s.axes.size()) entries_.assign(s.axes.size(), Entry{});
  std::vector<AxisFigures> out;
  for (int a = 0; a < s.naxes(); ++a) {
    Entry& e = entries_[a];
    const AxisSpec& ax = s.axes[a];
    if (!e.valid || e.T != s.T() || !(e.plant == ax.plant) || !(e.controller == ax.controller)) {
      e.figures = axisFigures(s, a);
      e.T = s.T();
      e.plant = ax.plant;
      e.controller = ax.controller;
      e.valid = true;
    }
    out.push_back(e.figures);
  }
  return out;
}

}  // namespace cl::tune
