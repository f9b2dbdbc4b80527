#include "export/result_export.h"
#include "util/format.h"

#include <QFileInfo>
#include <QSaveFile>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/results_io.h"
#include "panels/results_panel.h"

namespace cl::gui {

namespace {

std::string g(double v, int digits) { return formatSignificant(v, digits); }

double valueAt(const Json& m, const std::string& key) {
  const Json* v = io::metricAt(m, key);
  return v && v->is_number() ? v->get<double>() : NAN;
}

double paperAt(const RunOutput& out, const std::string& key) {
  const Json& p = out.scenario.paper;
  if (!p.is_object() || !p.contains("values") || !p["values"].contains(key) || !p["values"][key].is_number())
    return NAN;
  return p["values"][key].get<double>();
}

bool hasPaper(const RunOutput& out) { return out.scenario.paper.is_object() && out.scenario.paper.contains("values"); }

// CSV fields with commas or quotes are quoted, quotes doubled.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string metricsCsv(const RunOutput& out) {
  // Raw file units (mm, mm^2, s): the CSV is for further processing.
  std::string s = "key,quantity,value";
  const bool paper = hasPaper(out);
  if (paper) s += ",paper,ratio";
  s += "\n";
  for (const MetricRow& r : metricRows(out)) {
    const double v = valueAt(out.metrics, r.key);
    s += csvField(r.key) + "," + csvField(r.label.toStdString()) + "," + g(v, 10);
    if (paper) {
      const double p = paperAt(out, r.key);
      s += "," + g(p, 10) + "," + (std::isfinite(p) && p != 0 && std::isfinite(v) ? g(v / p, 6) : std::string());
    }
    s += "\n";
  }
  return s;
}

std::string metricsMarkdown(const RunOutput& out) {
  std::ostringstream os;
  os << "# " << out.scenario.name << "\n\n";
  const bool paper = hasPaper(out);
  if (paper) os << "Paper: " << out.scenario.paper.value("source", std::string("(source not given)")) << "\n\n";
  os << (paper ? "| Quantity | Ours | Paper | Ours / paper |\n|---|---:|---:|---:|\n" : "| Quantity | Ours |\n|---|---:|\n");
  for (const MetricRow& r : metricRows(out)) {
    const double v = valueAt(out.metrics, r.key);
    const std::string unit = r.unit.isEmpty() ? std::string() : " " + r.unit.toStdString();
    os << "| " << r.label.toStdString() << " | " << g(v * r.scale, 4) << unit;
    if (paper) {
      const double p = paperAt(out, r.key);
      os << " | " << (std::isfinite(p) ? g(p * r.scale, 4) + unit : std::string()) << " | "
         << (std::isfinite(p) && p != 0 && std::isfinite(v) ? g(v / p, 3) : std::string());
    }
    os << " |\n";
  }
  return os.str();
}

std::string metricsJsonText(const RunOutput& out) { return out.metrics.dump(2) + "\n"; }

std::string traceCsv(const RunOutput& out) {
  std::ostringstream os;
  io::writeTraceCsv(os, out.result.trace);
  return os.str();
}

bool writeTextFile(const QString& file, const std::string& text, QString* error) {
  QSaveFile f(file);
  if (!f.open(QIODevice::WriteOnly)) {
    if (error) *error = "cannot write " + file + ": " + f.errorString();
    return false;
  }
  f.write(text.data(), static_cast<qint64>(text.size()));
  if (!f.commit()) {
    if (error) *error = "cannot write " + file + ": " + f.errorString();
    return false;
  }
  return true;
}

MetricsFormat metricsFormatFor(const QString& file) {
  const QString ext = QFileInfo(file).suffix().toLower();
  if (ext == "csv") return MetricsFormat::Csv;
  if (ext == "md" || ext == "markdown") return MetricsFormat::Markdown;
  return MetricsFormat::Json;
}

bool exportMetrics(const RunOutput& out, const QString& file, QString* error) {
  switch (metricsFormatFor(file)) {
    case MetricsFormat::Csv: return writeTextFile(file, metricsCsv(out), error);
    case MetricsFormat::Markdown: return writeTextFile(file, metricsMarkdown(out), error);
    case MetricsFormat::Json: break;
  }
  return writeTextFile(file, metricsJsonText(out), error);
}

bool exportTrace(const RunOutput& out, const QString& file, QString* error) {
  return writeTextFile(file, traceCsv(out), error);
}

}  // namespace cl::gui
