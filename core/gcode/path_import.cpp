#include "gcode/path_import.h"

#include <filesystem>
#include <iostream>

#include "gcode/chain.h"
#include "gcode/csv_reader.h"
#include "gcode/dxf_reader.h"
#include "gcode/gcode.h"
#include "gcode/path_build.h"

namespace cl::io {

namespace {

const ModelDesc& gcodeDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "path";
    m.type = "gcode";
    m.label = "G-code program";
    m.doc = "RS-274/NGC as LinuxCNC reads it (docs/gcode.md); the path follows the feed moves at their F.";
    m.params = {
        ParamDesc::text("file", "File", "", "the program (.ngc), relative to the scenario file; or give text").opt(),
        ParamDesc::text("text", "Program", "", "the program itself, instead of a file").opt(),
        ParamDesc::choice("rapids", "Rapids", {"skip", "simulate"}, "skip",
                          "skip: rapids are drawn, not followed (those between feed chains stay as rapid "
                          "pieces); simulate: rapids are followed at rapid_mm_s"),
        ParamDesc::choice("chain", "Feed chains", {"all", "first", "longest"}, "all",
                          "which runs of feed moves between rapids make the path"),
        ParamDesc::choice("feed", "Feed", {"program", "scenario"}, "program",
                          "program: each move at its F; scenario: every move at the scenario's feed"),
        ParamDesc::real("rapid_mm_s", "Rapid rate", "mm/s", 100.0, 0.0, 1e5, "speed of rapid moves").exclusiveMin(),
        ParamDesc::choice("units", "Start units", {"mm", "inch"}, "mm", "units before any G20/G21 (G21 = mm)"),
        ParamDesc::boolean("block_delete", "Block delete", true, "skip lines that start with '/'"),
        ParamDesc::integer("max_loop_iterations", "Loop limit", 1e6, 1, 1e9,
                           "loop iterations allowed in the whole run before it counts as a runaway loop"),
    };
    return m;
  }();
  return d;
}

const ModelDesc& dxfDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "path";
    m.type = "dxf";
    m.label = "DXF drawing";
    m.doc = "LINE, ARC, CIRCLE, ELLIPSE, LWPOLYLINE/POLYLINE (bulges) and SPLINE entities joined into contours.";
    m.params = {
        ParamDesc::text("file", "File", "", "the drawing (.dxf, ASCII), relative to the scenario file"),
        ParamDesc::text("layer", "Layer", "", "only entities on this layer (any case); absent = all layers").opt(),
        ParamDesc::choice("chain", "Contours", {"longest", "first", "all"}, "longest",
                          "which contour to follow; all = every contour, joined by rapid pieces"),
        ParamDesc::real("tolerance_mm", "Join tolerance", "mm", 0.001, 0.0, 10.0,
                        "entity ends closer than this are joined")
            .exclusiveMin(),
        ParamDesc::choice("units", "Units", {"auto", "mm", "inch"}, "auto", "auto = from the header's $INSUNITS"),
    };
    return m;
  }();
  return d;
}

const ModelDesc& csvDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "path";
    m.type = "csv";
    m.label = "CSV points";
    m.doc = "x,y or x,y,z per line (optional header, # comments) as a polyline or an interpolating cubic B-spline.";
    m.params = {
        ParamDesc::text("file", "File", "", "the point list (.csv), relative to the scenario file"),
        ParamDesc::choice("as", "Curve", {"polyline", "spline"}, "polyline",
                          "polyline: straight segments; spline: cubic B-spline through the points"),
        ParamDesc::boolean("closed", "Closed", false, "return to the first point"),
        ParamDesc::choice("units", "Units", {"mm", "inch"}, "mm", "units of the coordinates"),
    };
    return m;
  }();
  return d;
}

// Resolves `file` against baseDir and checks it can be read; errors at the key.
std::string resolveFile(const JsonNode& path, const ParamValues& v, const std::string& baseDir) {
  namespace fs = std::filesystem;
  const std::string& f = v.text("file");
  if (f.empty()) {
    if (path.has("file")) path.at("file").fail("file must not be empty");
    path.fail("this path needs a file");
  }
  fs::path p(f);
  if (p.is_relative() && !baseDir.empty()) p = fs::path(baseDir) / p;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    path.at("file").fail("cannot open '" + f + "'" + (p.string() != f ? " (looked for " + p.string() + ")" : std::string()));
  return p.string();
}

void pass(const gcode::Program& p, const WarningSink& warn) {
  for (const auto& w : p.warnings) warn(w.formatted());
}

std::unique_ptr<geo::Curve> importGcode(const JsonNode& path, const ParamValues& v, const std::string& baseDir,
                                        const WarningSink& warn) {
  bool hasFile = path.has("file"), hasText = path.has("text");
  if (hasFile && hasText) path.at("text").failKey("give either file or text, not both");
  if (!hasFile && !hasText) path.fail("a gcode path needs file or text");
  gcode::GcodeOptions go;
  go.inch = v.text("units") == "inch";
  go.blockDelete = v.get("block_delete") != 0.0;
  go.maxLoopIterations = static_cast<long long>(v.get("max_loop_iterations"));
  gcode::Program prog;
  std::string name;
  if (hasFile) {
    name = resolveFile(path, v, baseDir);
    prog = gcode::readGcodeFile(name, go);
  } else {
    JsonNode t = path.at("text");
    std::string doc = path.doc() ? path.doc()->fileName() : std::string();
    name = doc.empty() ? t.name() : doc + " (" + t.name() + ")";
    go.subroutineDir = baseDir;
    prog = gcode::readGcode(v.text("text"), name, go);
  }
  pass(prog, warn);
  gcode::BuildOptions bo;
  bo.rapids = v.text("rapids") == "simulate" ? gcode::BuildOptions::Rapids::Simulate : gcode::BuildOptions::Rapids::Skip;
  const std::string& ch = v.text("chain");
  bo.chain = ch == "first" ? gcode::BuildOptions::Chain::First
             : ch == "longest" ? gcode::BuildOptions::Chain::Longest
                               : gcode::BuildOptions::Chain::All;
  bo.rapidMmS = v.get("rapid_mm_s");
  bo.programFeed = v.text("feed") == "program";
  bo.fileForErrors = name;
  return gcode::buildPath(prog, bo);
}

std::unique_ptr<geo::Curve> importDxf(const JsonNode& path, const ParamValues& v, const std::string& baseDir,
                                      const WarningSink& warn) {
  std::string file = resolveFile(path, v, baseDir);
  gcode::DxfOptions o;
  if (v.has("layer")) o.layer = v.text("layer");
  const std::string& u = v.text("units");
  o.units = u == "mm" ? gcode::DxfOptions::Units::Mm : u == "inch" ? gcode::DxfOptions::Units::Inch : gcode::DxfOptions::Units::Auto;
  gcode::DxfDrawing d = gcode::readDxf(file, o);
  pass(d.program, warn);
  if (d.pieces.empty()) {
    std::string list;
    for (const auto& l : d.layers) list += (list.empty() ? "" : ", ") + l;
    if (!o.layer.empty())
      path.at("layer").fail("no LINE, ARC, CIRCLE, ELLIPSE, POLYLINE or SPLINE on layer '" + o.layer + "'" +
                            (list.empty() ? std::string() : " (layers that have them: " + list + ")"));
    throw InputError(SourceLoc{file, 1, 1}, "the drawing has no LINE, ARC, CIRCLE, ELLIPSE, POLYLINE or SPLINE entities");
  }
  double tol = v.get("tolerance_mm");
  gcode::Program chained = gcode::chainPieces(d.program, d.pieces, tol);
  gcode::BuildOptions bo;
  const std::string& ch = v.text("chain");
  bo.chain = ch == "first" ? gcode::BuildOptions::Chain::First
             : ch == "all" ? gcode::BuildOptions::Chain::All
                           : gcode::BuildOptions::Chain::Longest;
  bo.programFeed = false;  // a drawing has no feeds: the scenario's feed applies
  bo.gapTol = std::max(tol, 1e-6);
  bo.fileForErrors = file;
  return gcode::buildPath(chained, bo);
}

std::unique_ptr<geo::Curve> importCsv(const JsonNode& path, const ParamValues& v, const std::string& baseDir) {
  std::string file = resolveFile(path, v, baseDir);
  gcode::CsvOptions o;
  o.spline = v.text("as") == "spline";
  o.closed = v.get("closed") != 0.0;
  o.mmPerUnit = v.text("units") == "inch" ? 25.4 : 1.0;
  gcode::Program p = gcode::readCsvPath(file, o);
  gcode::BuildOptions bo;
  bo.programFeed = false;
  bo.fileForErrors = file;
  return gcode::buildPath(p, bo);
}

}  // namespace

const std::vector<PathFormat>& pathFormats() {
  static const std::vector<PathFormat> formats = {
      {"gcode", "G-code", {"ngc", "nc", "gcode", "tap", "cnc"}},
      {"dxf", "DXF drawing", {"dxf"}},
      {"csv", "CSV points", {"csv", "txt"}},
  };
  return formats;
}

std::string_view pathTypeForFile(std::string_view file) {
  std::size_t dot = file.find_last_of('.'), slash = file.find_last_of("/\\");
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return {};
  std::string ext(file.substr(dot + 1));
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  for (const PathFormat& f : pathFormats())
    for (std::string_view e : f.extensions)
      if (e == ext) return f.type;
  return {};
}

std::string pathFileFilter(std::string_view type) {
  auto patterns = [](const PathFormat& f) {
    std::string s;
    for (std::string_view e : f.extensions) s += (s.empty() ? "*." : " *.") + std::string(e);
    return s;
  };
  std::string all, each;
  for (const PathFormat& f : pathFormats()) {
    if (!type.empty() && f.type != type) continue;
    all += (all.empty() ? "" : " ") + patterns(f);
    each += std::string(f.label) + " (" + patterns(f) + ");;";
  }
  if (type.empty()) return "Path files (" + all + ");;" + each + "All files (*)";
  return each + "All files (*)";
}

std::vector<const ModelDesc*> importPathDescs() { return {&gcodeDesc(), &dxfDesc(), &csvDesc()}; }

std::unique_ptr<geo::Curve> importPath(const JsonNode& path, std::string_view type, const std::string& baseDir,
                                       const WarningSink& warn) {
  WarningSink sink = warn ? warn : WarningSink([](const std::string&) {});
  if (type == "gcode") return importGcode(path, readParams(path, gcodeDesc()), baseDir, sink);
  if (type == "dxf") return importDxf(path, readParams(path, dxfDesc()), baseDir, sink);
  if (type == "csv") return importCsv(path, readParams(path, csvDesc()), baseDir);
  if (path.has("type")) path.at("type").fail("'" + std::string(type) + "' is not a file path type (gcode, dxf or csv)");
  path.fail("'" + std::string(type) + "' is not a file path type (gcode, dxf or csv)");
}

std::unique_ptr<geo::Curve> importPath(const JsonNode& path, std::string_view type, const std::string& baseDir) {
  return importPath(path, type, baseDir, [](const std::string& w) { std::cerr << w << "\n"; });
}

}  // namespace cl::io
