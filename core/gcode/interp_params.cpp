// The interpreter's parameter store: numbered parameters (with the ones that
// mirror offsets and positions), named locals and globals, and the read-only
// predefined names LinuxCNC offers.
#include "gcode/interp.h"

namespace cl::gcode {

namespace {
bool coordParam(int i, int& system, int& axis) {
  if (i < 5221 || i > 5390) return false;
  system = (i - 5221) / 20;
  axis = (i - 5221) % 20;
  return axis <= 9;
}
}  // namespace

double Interp::numbered(int i) const {
  double u = unit();
  int k = 0, a = 0;
  if (i >= 5161 && i <= 5163) return home28_[i - 5161] / u;
  if (i >= 5181 && i <= 5183) return home30_[i - 5181] / u;
  if (i == 5210) return g92Applied_ ? 1.0 : 0.0;
  if (i >= 5211 && i <= 5213) return g92Saved_[i - 5211] / u;
  if (i == 5220) return modal_.coordSystem + 1;
  if (coordParam(i, k, a) && a <= 2) return coord_[static_cast<std::size_t>(k)][a] / u;
  if (i == 5400) return currentTool_;
  if (i >= 5420 && i <= 5422) return programPos()[i - 5420];
  if (i >= 5423 && i <= 5428) return 0.0;
  return num_[static_cast<std::size_t>(i)];
}

void Interp::setNumbered(int i, double v, const Cursor& c, int col) {
  double u = unit();
  int k = 0, a = 0;
  if (i == 5220 || (i >= 5420 && i <= 5428) || i == 5400)
    c.fail(col, "parameter #" + std::to_string(i) + " is read-only");
  if (i >= 5161 && i <= 5163) home28_[i - 5161] = v * u;
  else if (i >= 5181 && i <= 5183) home30_[i - 5181] = v * u;
  else if (i == 5210) g92Applied_ = v != 0.0;
  else if (i >= 5211 && i <= 5213) g92Saved_[i - 5211] = v * u;
  else if (coordParam(i, k, a) && a <= 2) coord_[static_cast<std::size_t>(k)][a] = v * u;
  else if (coordParam(i, k, a) && a == 9 && v != 0.0)
    c.fail(col, "coordinate system rotation (#" + std::to_string(i) + ") is not supported");
  else num_[static_cast<std::size_t>(i)] = v;
}

bool Interp::predefined(std::string_view n, double& v) const {
  const Modal& m = modal_;
  if (n == "_x" || n == "_y" || n == "_z") v = programPos()[n[1] - 'x'];
  else if (n == "_feed") v = m.feed / unit();
  else if (n == "_rpm") v = m.speed;
  else if (n == "_metric") v = m.inch ? 0 : 1;
  else if (n == "_imperial") v = m.inch ? 1 : 0;
  else if (n == "_absolute") v = m.incremental ? 0 : 1;
  else if (n == "_incremental") v = m.incremental ? 1 : 0;
  else if (n == "_inverse_time") v = m.feedMode == 930;
  else if (n == "_units_per_minute") v = m.feedMode == 940;
  else if (n == "_units_per_rev") v = m.feedMode == 950;
  else if (n == "_coord_system") {
    static const int codes[] = {540, 550, 560, 570, 580, 590, 591, 592, 593};
    v = codes[m.coordSystem];
  } else if (n == "_plane") v = m.plane == Plane::XY ? 170 : m.plane == Plane::ZX ? 180 : 190;
  else if (n == "_motion_mode") v = m.motion;
  else if (n == "_ijk_absolute_mode") v = m.arcAbsolute;
  else if (n == "_retract_r_plane") v = m.retractToR;
  else if (n == "_retract_old_z") v = !m.retractToR;
  else if (n == "_spindle_on") v = m.spindle != 5;
  else if (n == "_spindle_cw") v = m.spindle == 3;
  else if (n == "_current_tool") v = currentTool_;
  else if (n == "_selected_tool") v = selectedTool_;
  else if (n == "_call_level") v = static_cast<double>(frames_.size());
  else if (n == "_line") v = static_cast<double>(line_ + 1);
  else return false;
  return true;
}

bool Interp::named(std::string_view name, double& value) const {
  if (!name.empty() && name[0] == '_') {
    if (predefined(name, value)) return true;
    auto it = globals_.find(name);
    if (it == globals_.end()) return false;
    value = it->second;
    return true;
  }
  const NamedParams& local = locals_.back();
  auto it = local.find(name);
  if (it == local.end()) return false;
  value = it->second;
  return true;
}

void Interp::setNamed(std::string_view name, double v, const Cursor& c, int col) {
  NamedParams& map = (!name.empty() && name[0] == '_') ? globals_ : locals_.back();
  double dummy = 0.0;
  if (&map == &globals_ && predefined(name, dummy))
    c.fail(col, "parameter #<" + std::string(name) + "> is read-only");
  auto it = map.find(name);
  if (it != map.end()) it->second = v;
  else map.emplace(std::string(name), v);
}

void Interp::applyAssignments(const Block& b, const Cursor& c) {
  for (const Assignment& a : b.assigns) {
    if (a.number > 0) setNumbered(a.number, a.value, c, a.col);
    else setNamed(b.name(a), a.value, c, a.col);
  }
}

}  // namespace cl::gcode
