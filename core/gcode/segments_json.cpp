#include "gcode/segments_json.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace cl::gcode {

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  double r = std::round(v * 1e6) / 1e6;
  if (r == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", r);
  std::string s(buf);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

namespace {

void vec(std::string& o, const Vec3& v) {
  o += '[';
  o += jsonNumber(v.x());
  o += ',';
  o += jsonNumber(v.y());
  o += ',';
  o += jsonNumber(v.z());
  o += ']';
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      o += buf;
      continue;
    }
    o += c;
  }
  return o + "\"";
}

const char* formName(Spline::Form f) {
  switch (f) {
    case Spline::Form::Cubic: return "cubic";
    case Spline::Form::Quadratic: return "quadratic";
    case Spline::Form::Nurbs: return "nurbs";
    case Spline::Form::BSpline: return "bspline";
  }
  return "bspline";
}

}  // namespace

void writeSegments(std::ostream& os, const Program& p) {
  os << "[";
  std::string o;
  for (std::size_t i = 0; i < p.moves.size(); ++i) {
    const Move& m = p.moves[i];
    o.clear();
    o += i ? ",\n" : "\n";
    o += "{\"kind\":\"";
    o += kindName(m.kind);
    o += "\",\"from\":";
    vec(o, m.from);
    o += ",\"to\":";
    vec(o, m.to);
    if (m.kind == MoveKind::Arc) {
      o += ",\"center\":";
      vec(o, m.center);
      o += m.ccw ? ",\"ccw\":true" : ",\"ccw\":false";
      o += ",\"plane\":\"";
      o += planeName(m.plane);
      o += "\",\"radius\":" + jsonNumber(m.radius);
      if (m.radiusEnd > 0.0) o += ",\"end_radius\":" + jsonNumber(m.radiusEnd);
      o += ",\"turns\":" + std::to_string(m.turns);
      o += ",\"sweep_deg\":" + jsonNumber(m.sweep * 180.0 / std::numbers::pi);
    }
    if (m.kind == MoveKind::Spline) {
      const Spline& s = p.splines[m.spline];
      o += ",\"form\":\"";
      o += formName(s.form);
      o += "\",\"degree\":" + std::to_string(s.degree) + ",\"points\":[";
      for (std::size_t k = 0; k < s.points.size(); ++k) {
        if (k) o += ',';
        vec(o, s.points[k]);
      }
      o += "]";
      if (!s.weights.empty()) {
        o += ",\"weights\":[";
        for (std::size_t k = 0; k < s.weights.size(); ++k) o += (k ? "," : "") + jsonNumber(s.weights[k]);
        o += "]";
      }
      o += ",\"knots\":[";
      for (std::size_t k = 0; k < s.knots.size(); ++k) o += (k ? "," : "") + jsonNumber(s.knots[k]);
      o += "]";
    }
    if (m.kind != MoveKind::Rapid) o += ",\"feed_mm_s\":" + jsonNumber(m.feed);
    o += ",\"line\":" + std::to_string(m.line);
    if (m.file != 0) o += ",\"file\":" + quoted(p.files[m.file]);
    o += "}";
    os << o;
  }
  os << (p.moves.empty() ? "]\n" : "\n]\n");
}

void writeSummary(std::ostream& os, const Program& p, const Summary& s, const SummaryExtras& x) {
  std::string o = "{\n";
  auto line = [&](const std::string& key, const std::string& value, bool last = false) {
    o += "  \"" + key + "\": " + value + (last ? "\n" : ",\n");
  };
  auto v3 = [](const Vec3& v) {
    std::string t;
    vec(t, v);
    return t;
  };
  line("file", quoted(x.file));
  line("moves", std::to_string(s.moves));
  line("feed_moves", std::to_string(s.feedMoves));
  line("rapid_moves", std::to_string(s.rapidMoves));
  line("lines", std::to_string(s.lines));
  line("arcs", std::to_string(s.arcs));
  line("splines", std::to_string(s.splines));
  line("feed_length_mm", jsonNumber(s.feedLength));
  line("rapid_length_mm", jsonNumber(s.rapidLength));
  line("bounding_box_mm", "{\"min\": " + v3(s.lo) + ", \"max\": " + v3(s.hi) + "}");
  line("feed_profile", quoted(x.profile));
  line("rapid_mm_s", jsonNumber(x.rapidMmS));
  if (x.profile == "constant") {
    // Without a feed for every feed move the feed and total times are unknown: null.
    std::string feedT = s.feedTimeKnown ? jsonNumber(s.feedTime) : "null";
    std::string totalT = s.feedTimeKnown ? jsonNumber(s.totalTime()) : "null";
    line("cycle_time_s", "{\"feed\": " + feedT + ", \"rapid\": " + jsonNumber(s.rapidTime) + ", \"dwell\": " +
                             jsonNumber(s.dwellTime) + ", \"total\": " + totalT + "}");
  } else {
    bool known = x.motionTime >= 0;
    line("cycle_time_s", "{\"motion\": " + (known ? jsonNumber(x.motionTime) : std::string("null")) +
                             ", \"dwell\": " + jsonNumber(s.dwellTime) + ", \"total\": " +
                             (known ? jsonNumber(x.motionTime + s.dwellTime) : std::string("null")) + "}");
  }
  line("blocks", std::to_string(p.blocks));
  line("warnings", std::to_string(p.warnings.size()), x.pathPieces < 0);
  if (x.pathPieces >= 0)
    line("path", "{\"pieces\": " + std::to_string(x.pathPieces) + ", \"length_mm\": " + jsonNumber(x.pathLength) + "}", true);
  o += "}\n";
  os << o;
}

}  // namespace cl::gcode
