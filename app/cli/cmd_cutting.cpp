// contourlab-cli cutting identify|fit|forces: the end-milling force workbench of
// seed 003 headless (SPEC section 9, docs/cutting.md). Every output is built in
// memory first, so bad input prints one error line and nothing on stdout.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include "commands.h"
#include "cutting/holdout.h"
#include "cutting/num_text.h"
#include "util/error.h"

namespace cl::cli {

namespace {

using namespace cl::cutting;

const char* kUsage =
    "usage: contourlab-cli cutting identify DATA.csv\n"
    "       contourlab-cli cutting fit DATA.csv --method lms-a|lms-b|nn [--hidden N] [--epochs N]\n"
    "                      [--omit N] [--repeats K] [--seed S] [--out MODEL.json]\n"
    "       contourlab-cli cutting forces --diameter MM --flutes N --helix-deg DEG --radial MM --axial MM\n"
    "                      --rpm RPM --feed MM_PER_MIN (--kt N_PER_MM2 --kr K | --model MODEL.json)\n"
    "                      [--up] [--revs N] [--steps N] [--discs N]\n";

// parseArgs keeps repeated options; here a repeated option is a mistake, not an override.
ParsedArgs parseOnce(const Args& args, const std::vector<OptionSpec>& specs) {
  ParsedArgs a = parseArgs(args, specs);
  for (std::size_t i = 0; i < a.options.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (a.options[i].first == a.options[j].first) throw InputError({}, "option " + a.options[i].first + " is given twice");
  return a;
}

double parseNumber(const ParsedArgs& a, const std::string& name) {
  std::string s = a.value(name);
  double v = 0.0;
  const char* b = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  auto r = std::from_chars(b, s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
    throw InputError({}, "option " + name + ": '" + s + "' is not a number");
  return v;
}

long long parseInteger(const ParsedArgs& a, const std::string& name, long long lo, long long hi) {
  std::string s = a.value(name);
  long long v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw InputError({}, "option " + name + ": '" + s + "' is not a whole number");
  if (v < lo || v > hi)
    throw InputError({}, "option " + name + " = " + s + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

std::string oneFile(const ParsedArgs& a, const char* sub) {
  if (a.positional.size() != 1)
    throw InputError({}, std::string("cutting ") + sub + " needs exactly one DATA.csv (got " +
                             std::to_string(a.positional.size()) + ")");
  return a.positional[0];
}

// CSV cell: quoted when it holds a comma or a quote.
std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// ------------------------------------------------------------------ identify

int identifyCmd(const Args& args) {
  ParsedArgs a = parseOnce(args, {});
  TestSet set = loadTestsCsv(oneFile(a, "identify"));
  std::ostringstream out, warn;
  out << "test,kt_n_per_mm2,kr,status,feed_per_tooth_mm,cutting_speed_m_min,engagement_deg,note\n";
  for (const auto& t : set.tests) {
    Identification id = identify(t.cond, t.fxN, t.fyN);
    out << csvCell(t.id) << ',';
    if (id.physical) out << numText(id.k.ktNmm2) << ',' << numText(id.k.kr) << ",ok,";
    else out << ",,no_solution,";
    out << numText(t.cond.feedPerToothMm()) << ',' << numText(t.cond.cuttingSpeedMMin()) << ','
        << numText(t.cond.engagementRad() * 180.0 / std::numbers::pi) << ',' << csvCell(id.reason) << '\n';
    if (!id.physical)
      warn << "warning: " << set.fileName << ':' << t.line << ": test " << t.id << " has no physical solution: " << id.reason
           << '\n';
  }
  std::cout << out.str();
  std::cerr << warn.str();
  return 0;
}

// ------------------------------------------------------------------ fit

// Percentages to 1e-4 %: an exact fit prints 0, not the last bits of a sum.
double pct(double x) { return roundSig(std::round(x * 1e4) / 1e4); }

Json errorsJson(const ErrorSummary& all, const ErrorSummary* held) {
  Json j = {{"fx_pct", pct(all.fxPct)}, {"fy_pct", pct(all.fyPct)}};
  if (held) {
    j["fx_omitted_pct"] = pct(held->fxPct);
    j["fy_omitted_pct"] = pct(held->fyPct);
  }
  return j;
}

Json trainingJson(const MlpTrainReport& r) {
  return {{"epochs", r.epochs}, {"converged", r.converged}, {"final_rms", roundSig(r.finalRms)}};
}

Json perTestJson(const PreparedTests& data, const std::vector<TestPrediction>& p) {
  Json rows = Json::array();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const CuttingTest& t = data.tests[i];
    const TestPrediction& x = p[i];
    rows.push_back({{"test", t.id},
                    {"kt_n_per_mm2", roundSig(x.identified.ktNmm2)},
                    {"kr", roundSig(x.identified.kr)},
                    {"kt_fit_n_per_mm2", roundSig(x.predicted.ktNmm2)},
                    {"kr_fit", roundSig(x.predicted.kr)},
                    {"fx_n", t.fxN},
                    {"fx_fit_n", roundSig(x.predictedForces.fx)},
                    {"fy_n", t.fyN},
                    {"fy_fit_n", roundSig(x.predictedForces.fy)},
                    {"fx_err_pct", std::isfinite(x.fxErrPct) ? Json(pct(x.fxErrPct)) : Json(nullptr)},
                    {"fy_err_pct", std::isfinite(x.fyErrPct) ? Json(pct(x.fyErrPct)) : Json(nullptr)}});
  }
  return rows;
}

// Writes the model file next to its final name first, so a failed run leaves no
// half-written file behind.
void writeModel(const std::string& path, const CoefficientModel& m) {
  namespace fs = std::filesystem;
  fs::path dst(path);
  if (path.empty()) throw argError("--out", "needs a file name, not an empty string");
  std::error_code sec;
  if (fs::is_directory(dst, sec)) throw argError("--out", "'" + path + "' is a folder; name the model file");
  std::random_device rd;
  fs::path tmp = dst.parent_path() / (".contourlab-tmp-" + std::to_string(rd()) + ".json");
  {
    std::ofstream f(tmp, std::ios::binary);
    f << m.toJson().dump(1) << '\n';
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw argError("--out", "cannot write the model file '" + path + "'" +
                                  (fs::is_directory(dst.parent_path().empty() ? fs::path(".") : dst.parent_path(), ec)
                                       ? std::string()
                                       : ": no such folder"));
    }
  }
  std::error_code ec;
  fs::rename(tmp, dst, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw argError("--out", "cannot write the model file '" + path + "': " + why);
  }
}

int fitCmd(const Args& args) {
  ParsedArgs a = parseOnce(args, {{"--method"}, {"--hidden"}, {"--epochs"}, {"--omit"}, {"--repeats"}, {"--seed"}, {"--out"}});
  std::string file = oneFile(a, "fit");
  if (!a.has("--method")) throw InputError({}, "cutting fit needs --method lms-a, lms-b or nn");
  std::string method = a.value("--method");
  if (method != "lms-a" && method != "lms-b" && method != "nn")
    throw InputError({}, "--method must be lms-a, lms-b or nn (got '" + method + "')");
  bool nn = method == "nn";
  for (const char* o : {"--hidden", "--epochs"})
    if (a.has(o) && !nn) throw InputError({}, std::string(o) + " applies to --method nn only");
  MlpOptions mo;
  if (a.has("--hidden")) mo.hidden = static_cast<int>(parseInteger(a, "--hidden", 1, MlpModel::kMaxHidden));
  if (a.has("--epochs")) mo.maxEpochs = static_cast<int>(parseInteger(a, "--epochs", 1, 10000000));
  std::uint64_t seed = a.has("--seed") ? static_cast<std::uint64_t>(parseInteger(a, "--seed", 0, std::numeric_limits<long long>::max())) : 1;
  bool study = a.has("--omit") || a.has("--repeats");
  int omit = a.has("--omit") ? static_cast<int>(parseInteger(a, "--omit", 0, 100000)) : 0;
  int repeats = a.has("--repeats") ? static_cast<int>(parseInteger(a, "--repeats", 1, 1000)) : (nn ? 1 : 0);
  if (a.has("--repeats") && !nn)
    throw InputError({}, "--repeats applies to --method nn only (a least-squares fit is deterministic)");

  TestSet set = loadTestsCsv(file);
  PreparedTests data = prepareTests(set.tests);
  Json j = {{"data", file}, {"method", method}, {"tests", set.tests.size()}, {"used", data.tests.size()}};
  Json excluded = Json::array();
  for (std::size_t i = 0; i < data.excluded.size(); ++i)
    excluded.push_back({{"test", data.excluded[i]}, {"reason", data.reasons[i]}});
  j["excluded"] = excluded;
  if (data.tests.empty()) throw InputError({file, 0, 0}, "no test has a physical (K_T, K_R) to fit");

  std::shared_ptr<const CoefficientModel> model;
  if (study) {
    HoldoutOptions ho;
    ho.omit = omit;
    ho.repeats = nn ? repeats : 0;
    ho.seed = seed;
    ho.mlp = mo;
    HoldoutResult r = [&] {
      try {
        return runHoldout(data, ho);
      } catch (const InputError& e) {
        // The only unlocated refusal of a hold-out study is its --omit count.
        if (e.loc().file.empty() && omit > 0 && e.message().rfind("cannot omit", 0) == 0) throw argError("--omit", e.message());
        throw;
      }
    }();
    Json s = {{"omit", omit}, {"repeats", ho.repeats}, {"seed", seed}, {"omitted", r.omitted}, {"trained_on", r.trainedOn}};
    bool held = omit > 0;
    s["lms_a"] = errorsJson(r.lmsA, held ? &r.lmsAOmitted : nullptr);
    s["lms_b"] = errorsJson(r.lmsB, held ? &r.lmsBOmitted : nullptr);
    if (nn) {
      s["hidden"] = mo.hidden;
      Json nets = Json::array();
      for (std::size_t k = 0; k < r.nets.size(); ++k) {
        Json n = errorsJson(r.nets[k].all, held ? &r.nets[k].omitted : nullptr);
        n["net"] = k + 1;
        n["seed"] = r.nets[k].seed;
        n["training"] = trainingJson(r.nets[k].training);
        nets.push_back(n);
      }
      s["nets"] = nets;
      s["nn_average"] = errorsJson(r.netAverage, held ? &r.netAverageOmitted : nullptr);
      model = r.bestNet;
    } else {
      model = method == "lms-a" ? r.lmsAModel : r.lmsBModel;
    }
    j["study"] = s;
  } else {
    if (nn) {
      mo.seed = seed;
      MlpTrainReport rep;
      auto net = std::make_shared<MlpModel>(fitMlp(data.samples, mo, &rep));
      Json t = trainingJson(rep);
      t["hidden"] = mo.hidden;
      t["seed"] = seed;
      j["training"] = t;
      model = net;
    } else {
      model = std::make_shared<LmsModel>(fitLms(method == "lms-a" ? LmsKind::A : LmsKind::B, data.samples));
    }
    auto p = predictTests(*model, data);
    j["errors"] = errorsJson(summarize(p), nullptr);
    j["per_test"] = perTestJson(data, p);
    j["model"] = model->toJson();
  }
  if (a.has("--out")) writeModel(a.value("--out"), *model);
  std::cout << j.dump(2) << '\n';
  return 0;
}

// ------------------------------------------------------------------ forces

int forcesCmd(const Args& args) {
  ParsedArgs a = parseOnce(args, {{"--diameter"}, {"--flutes"}, {"--helix-deg"}, {"--radial"}, {"--axial"}, {"--rpm"},
                                  {"--feed"}, {"--revs"}, {"--steps"}, {"--discs"}, {"--kt"}, {"--kr"}, {"--model"},
                                  {"--up", false}});
  if (!a.positional.empty()) throw InputError({}, "cutting forces takes no file argument (got '" + a.positional[0] + "')");
  for (const char* o : {"--diameter", "--flutes", "--helix-deg", "--radial", "--axial", "--rpm", "--feed"})
    if (!a.has(o)) throw InputError({}, std::string("cutting forces needs ") + o);
  CuttingConditions c;
  c.diameterMm = parseNumber(a, "--diameter");
  c.flutes = static_cast<int>(parseInteger(a, "--flutes", 1, 100));
  c.helixDeg = parseNumber(a, "--helix-deg");
  c.radialDepthMm = parseNumber(a, "--radial");
  c.axialDepthMm = parseNumber(a, "--axial");
  c.spindleRpm = parseNumber(a, "--rpm");
  c.feedMmMin = parseNumber(a, "--feed");
  c.mode = a.has("--up") ? MillingMode::Up : MillingMode::Down;
  try {
    validate(c);
  } catch (const InputError& e) {
    // The core names the quantity; the user typed an option: name that.
    static const std::pair<const char*, const char*> kOptionOf[] = {
        {"diameter", "--diameter"}, {"flutes", "--flutes"},     {"helix", "--helix-deg"}, {"radial", "--radial"},
        {"axial", "--axial"},       {"spindle", "--rpm"},       {"feed", "--feed"}};
    for (const auto& [word, option] : kOptionOf)
      if (e.message().rfind(word, 0) == 0) throw argError(option, e.message());
    throw;
  }
  int revs = a.has("--revs") ? static_cast<int>(parseInteger(a, "--revs", 1, 10000)) : 1;
  int steps = a.has("--steps") ? static_cast<int>(parseInteger(a, "--steps", 1, 100000)) : 360;
  int discs = a.has("--discs") ? static_cast<int>(parseInteger(a, "--discs", 1, 1000)) : 50;
  if (static_cast<long long>(revs) * steps > 10000000)
    throw InputError({}, "--revs x --steps = " + std::to_string(static_cast<long long>(revs) * steps) +
                             " rows is more than 10000000");

  bool fixed = a.has("--kt") || a.has("--kr");
  if (fixed && a.has("--model")) throw InputError({}, "give either --kt and --kr, or --model, not both");
  Coefficients k;
  if (a.has("--model")) {
    auto m = loadModel(a.value("--model"));
    k = m->predict(inputsOf(c));
    if (!(k.ktNmm2 > 0.0) || !(k.kr >= 0.0))
      throw InputError({a.value("--model"), 0, 0}, "the model predicts K_T = " + numText(k.ktNmm2) + " N/mm^2, K_R = " +
                                                       numText(k.kr) + " at these conditions (no physical force)");
  } else {
    if (!a.has("--kt") || !a.has("--kr")) throw InputError({}, "cutting forces needs --kt and --kr, or --model");
    k.ktNmm2 = parseNumber(a, "--kt");
    k.kr = parseNumber(a, "--kr");
    if (!(k.ktNmm2 > 0.0)) throw InputError({}, "--kt must be > 0 N/mm^2 (got " + numText(k.ktNmm2) + ")");
    if (k.kr < 0.0) throw InputError({}, "--kr must be >= 0 (got " + numText(k.kr) + ")");
  }
  std::vector<ForceSample> s;
  forceSeries(c, k, discs, steps, revs, s);
  std::string out = "t_s,angle_deg,fx_n,fy_n,f_n\n";
  out.reserve(out.size() + s.size() * 48);
  for (const auto& x : s) {
    out += numText(x.tS, 9) + ',' + numText(x.angleDeg, 9) + ',' + numText(x.f.fx) + ',' + numText(x.f.fy) + ',' +
           numText(x.f.resultant()) + '\n';
  }
  std::cout << out;
  return 0;
}

}  // namespace

int cmdCutting(const Args& args) {
  if (args.empty()) return fail(std::string("cutting needs a subcommand: identify, fit or forces"));
  const std::string& sub = args[0];
  Args rest(args.begin() + 1, args.end());
  if (sub == "--help" || sub == "-h" || sub == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (sub == "identify") return identifyCmd(rest);
  if (sub == "fit") return fitCmd(rest);
  if (sub == "forces") return forcesCmd(rest);
  return fail("unknown cutting subcommand '" + sub + "' (identify, fit or forces)");
}

}  // namespace cl::cli
