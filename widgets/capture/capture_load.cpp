#include "capture/capture_load.h"

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStringList>

#include <algorithm>
#include <chrono>

#include "capture/analyse.h"
#include "util/error.h"
#include "util/json_doc.h"

namespace cl::gui {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The first `max` bytes of a file (empty if unreadable).
QByteArray head(const QString& file, qint64 max) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.read(max);
}

// The lines of a file's head, without the last (possibly cut) one.
QStringList headLines(const QString& file) {
  const QByteArray h = head(file, 64 * 1024);
  QStringList lines = QString::fromUtf8(h).split('\n');
  if (h.size() == 64 * 1024 && lines.size() > 1) lines.removeLast();
  for (QString& l : lines) l = l.trimmed();
  return lines;
}

QStringList splitHeader(const QString& header) {
  const QChar sep = header.contains('\t') ? QChar('\t') : header.contains(';') ? QChar(';') : QChar(',');
  QStringList names = header.split(sep);
  for (QString& n : names) {
    n = n.trimmed();
    if (n.size() >= 2 && n.startsWith('"') && n.endsWith('"')) n = n.mid(1, n.size() - 2);
  }
  return names;
}

// The header line of a CSV-like table: the first line that is not empty and not
// a '#' comment.
QString headerLine(const QStringList& lines) {
  for (const QString& l : lines)
    if (!l.isEmpty() && !l.startsWith('#')) return l;
  return {};
}

bool isNumber(const QString& s) {
  bool ok = false;
  s.toDouble(&ok);
  return ok;
}

// halscope channel names: joint.N.motor-pos-cmd / joint.N.motor-pos-fb (or
// pos-cmd / pos-fb of joints and axes) give the commanded and actual position of
// joint N (0 = x, 1 = y, 2 = z, as trivkins numbers them).
Json halscopeColumns(const QStringList& names) {
  static const QRegularExpression re(R"(^(?:joint|axis)\.(\d)\.(?:motor-)?pos-(cmd|fb)$)");
  Json cols = Json::object();
  for (const QString& n : names) {
    const auto m = re.match(n);
    if (!m.hasMatch()) continue;
    const int j = m.captured(1).toInt();
    if (j > 2) continue;
    const std::string axis(1, "xyz"[j]);
    const std::string key = m.captured(2) == "cmd" ? axis + "r" : axis;
    if (!cols.contains(key)) cols[key] = n.toStdString();
  }
  const bool xy = cols.contains("xr") && cols.contains("x") && cols.contains("yr") && cols.contains("y");
  return xy ? cols : Json();
}

// The capture description of a raw file that captureKind() recognised.
Json synthesizedDescription(const QString& file, CaptureKind kind) {
  const QFileInfo fi(file);
  Json cap = Json::object();
  cap["file"] = fi.absoluteFilePath().toStdString();
  if (kind == CaptureKind::Trace) {
    cap["format"] = "trace";
  } else if (kind == CaptureKind::Halscope) {
    const QStringList lines = headLines(file);
    cap["format"] = "halscope";
    cap["columns"] = halscopeColumns(splitHeader(lines.value(1)));
  } else {
    cap["format"] = "csv";
  }
  return Json{{"name", fi.fileName().toStdString()}, {"capture", cap}};
}

double drawTolerance(const geo::Curve& c) {
  geo::Vec3 lo, hi;
  const double diag = c.bounds(lo, hi) ? (hi - lo).norm() : std::max(c.length(), (c.end() - c.start()).norm());
  return std::max(diag * 2e-5, 1e-7);
}

}  // namespace

QString ShownCapture::name() const {
  return capture ? QString::fromStdString(capture->name) : QFileInfo(file).fileName();
}

double ShownCapture::durationS() const {
  if (!capture || capture->data.t.empty()) return 0.0;
  return capture->data.t.back() - capture->data.t.front();
}

std::size_t ShownCapture::samples() const { return capture ? capture->data.size() : 0; }

CaptureKind captureKind(const QString& file) {
  const QString suffix = QFileInfo(file).suffix().toLower();
  if (suffix == "json") {
    // Scenario and capture files are small; a parse on the GUI thread is cheap.
    if (QFileInfo(file).size() > 16 * 1024 * 1024) return CaptureKind::NotCapture;
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) return CaptureKind::NotCapture;
    const Json j = Json::parse(f.readAll().toStdString(), nullptr, false);
    return j.is_object() && j.contains("capture") && j["capture"].is_object() ? CaptureKind::Description
                                                                              : CaptureKind::NotCapture;
  }
  const QStringList lines = headLines(file);
  if (lines.isEmpty()) return CaptureKind::NotCapture;
  if (lines.first().startsWith("# Sampling period is"))
    return halscopeColumns(splitHeader(lines.value(1))).is_null() ? CaptureKind::NeedsDescription
                                                                  : CaptureKind::Halscope;
  const QString header = headerLine(lines);
  const QStringList names = splitHeader(header);
  if (names.size() >= 7 && names.mid(0, 7) == QStringList({"t", "xr", "yr", "zr", "x", "y", "z"}))
    return CaptureKind::Trace;
  const bool named = names.contains("xr") && names.contains("yr") && names.contains("x") && names.contains("y");
  if (named && names.contains("t")) return CaptureKind::Columns;
  // A table of numbers (halsampler) or other names: the columns must be mapped.
  const bool table = named || (!names.isEmpty() && std::all_of(names.begin(), names.end(), isNumber)) ||
                     header.split(QRegularExpression("\\s+")).size() >= 4;
  if (table && (suffix == "csv" || suffix == "tsv" || suffix == "txt" || suffix == "dat" || named))
    return CaptureKind::NeedsDescription;
  return CaptureKind::NotCapture;
}

namespace {
const char* const kNeedsDescription =
    "the columns of this recording cannot be guessed (a raw file opens by itself only with the header names "
    "t, xr, yr, x, y, as our trace.csv, or as a halscope log of joint.N.motor-pos-cmd/-fb); write a capture "
    "JSON that maps its columns (docs/captures.md, File > Open capture)";
}  // namespace

QString needsDescriptionText(const QString& file) { return QString("error: %1: %2").arg(file, kNeedsDescription); }

std::shared_ptr<RunOutput> captureRunOutput(const capture::LoadedCapture& c, capture::Analysis an) {
  auto out = std::make_shared<RunOutput>();
  out->metrics = capture::analysisMetricsJson(an, c);
  out->scenario = std::move(an.scenario);
  // The commanded geometry as written (the ballbar view recognises a circle by it).
  out->scenario.path = c.path;
  out->scenario.baseDir = c.baseDir;
  // The recording's period (after metrics.json, which stays exactly analyse's):
  // what the report and the views read as the scenario's T.
  if (c.data.nominalT > 0) out->scenario.sim.set("sampling_time_s", c.data.nominalT);
  out->path = an.path;
  out->result = std::move(an.result);
  out->referencePolyline = out->path->polyline(drawTolerance(*out->path));
  const Trace& tr = out->result.trace;
  for (auto& v : out->nearest) v.resize(tr.size());
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const geo::Vec3 p = out->path->point(tr.nearestU[k]);
    for (int a = 0; a < 3; ++a) out->nearest[a][k] = p[a];
  }
  for (const auto& w : c.data.warnings) {
    std::string s = "warning: " + w.loc.file;
    if (w.loc.line > 0) s += ":" + std::to_string(w.loc.line) + ":" + std::to_string(w.loc.col);
    out->warnings.push_back(s + ": " + w.message);
  }
  out->submitted = Clock::now();
  return out;
}

ShownCapturePtr loadCapture(const QString& file, const std::function<void(const QString&)>& stage) {
  auto say = [&](const char* s) {
    if (stage) stage(QString::fromLatin1(s));
  };
  const CaptureKind kind = captureKind(file);
  if (kind == CaptureKind::NeedsDescription) throw InputError({file.toStdString(), 0, 0}, kNeedsDescription);
  auto shown = std::make_shared<ShownCapture>();
  shown->file = QFileInfo(file).absoluteFilePath();
  say("reading");
  const auto t0 = std::chrono::steady_clock::now();
  auto c = std::make_shared<capture::LoadedCapture>();
  if (kind == CaptureKind::Description || kind == CaptureKind::NotCapture) {
    // NotCapture still goes to the reader: its located message says what is wrong.
    *c = capture::readCaptureFile(file.toStdString());
  } else {
    shown->synthesized = true;
    *c = capture::readCaptureDoc(JsonDoc::fromJson(synthesizedDescription(file, kind), file.toStdString()));
  }
  shown->readMs = msSince(t0);
  say("analysing");
  const auto t1 = std::chrono::steady_clock::now();
  capture::Analysis an = capture::analyseCapture(*c);
  say("preparing the plots");
  std::shared_ptr<RunOutput> out = captureRunOutput(*c, std::move(an));
  shown->analyseMs = msSince(t1);
  out->simulateMs = shown->analyseMs;  // the Results dock's timing line
  shown->output = std::move(out);
  shown->capture = std::move(c);
  return shown;
}

}  // namespace cl::gui
