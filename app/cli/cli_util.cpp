#include "cli_util.h"

#include <fcntl.h>   // AT_FDCWD
#include <stdio.h>   // renameat2 (glibc >= 2.28)

#include <algorithm>
#include <array>
#include <cerrno>
#include <iostream>
#include <random>
#include <set>
#include <system_error>

namespace cl::cli {

namespace fs = std::filesystem;

int fail(const std::string& formattedError) {
  std::string line = formattedError;
  for (char& c : line)
    if (c == '\n') c = ' ';
  if (line.rfind("error: ", 0) != 0) line = "error: " + line;
  std::cerr << line << std::endl;
  return 2;
}

InputError argError(const std::string& option, const std::string& message) {
  return InputError(SourceLoc{option, 0, 0}, message);
}

namespace {

// The files a ContourLab command writes into an output folder (SPEC sections 9 and
// 10). A folder holding only these may be replaced by a new run; anything else in it
// is the user's, and we refuse rather than delete it.
bool isResultFileName(const std::string& name) {
  static const std::array<const char*, 15> kNames = {
      "metrics.json", "trace.csv",   "study.csv",   "study.md",   "identified.json",
      "fit.json",     "frequency.json", "bode.csv", "measured.csv", "tuned.json", "result.json",
      "history.csv",  "autotune.json", "ballbar.json", "ballbar.pdf"};
  return std::any_of(kNames.begin(), kNames.end(), [&](const char* n) { return name == n; });
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// Absolute, normalised, symlinks of the existing part resolved, no trailing slash.
fs::path resolvedTarget(const fs::path& outDir) {
  std::error_code ec;
  fs::path abs = fs::absolute(outDir, ec);
  if (ec) abs = outDir;
  fs::path t = fs::weakly_canonical(abs, ec);
  if (ec) t = abs.lexically_normal();
  if (!t.has_filename() && t.has_parent_path() && t != t.root_path()) t = t.parent_path();
  return t;
}

// Throws unless `target` (resolved) may be replaced by a new output folder.
void checkTarget(const fs::path& outDir, const fs::path& target, const std::string& option,
                 const std::set<std::string>& alsoOurs) {
  if (target.empty() || target == target.root_path() || target.filename() == "..")
    throw argError(option, quoted(outDir) + " cannot be an output folder; name a new or empty folder");
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    const fs::path rel = cwd.lexically_relative(target);
    if (!rel.empty() && *rel.begin() != "..")
      throw argError(option, quoted(outDir) + (rel == "." ? " is" : " holds") +
                                 " the current folder, which a run would replace; name a folder below it");
  }
  const fs::file_status st = fs::status(target, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw argError(option, "cannot use " + quoted(outDir) + ": " + ec.message());
  if (!fs::exists(st)) {
    // The nearest existing folder above must be a folder, not a file.
    for (fs::path up = target.parent_path(); !up.empty(); up = up.parent_path()) {
      const fs::file_status ust = fs::status(up, ec);
      if (fs::exists(ust)) {
        if (!fs::is_directory(ust)) throw argError(option, quoted(outDir) + " is below " + quoted(up) + ", which is a file");
        break;
      }
      if (up == up.root_path()) break;
    }
    return;
  }
  if (!fs::is_directory(st)) throw argError(option, quoted(outDir) + " is a file, not a folder");
  fs::directory_iterator it(target, ec), end;
  if (ec) throw argError(option, "cannot read the folder " + quoted(outDir) + ": " + ec.message());
  for (; it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code sec;
    const bool plainFile = fs::is_regular_file(it->symlink_status(sec));
    if (!plainFile || !(isResultFileName(name) || alsoOurs.count(name)))
      throw argError(option, quoted(outDir) + " holds '" + name +
                                 "', which is not a ContourLab result; a run replaces the whole folder, so name a "
                                 "new or empty one");
  }
  if (ec) throw argError(option, "cannot read the folder " + quoted(outDir) + ": " + ec.message());
}

std::string randomSuffix() {
  std::random_device rd;
  const char* hex = "0123456789abcdef";
  std::string s;
  for (int i = 0; i < 4; ++i) {
    unsigned v = rd();
    for (int k = 0; k < 4; ++k, v >>= 4) s += hex[v & 15u];
  }
  return s;
}

// A fresh, empty folder beside `target` whose name starts with a dot.
fs::path makeSibling(const fs::path& target, const char* kind, const fs::path& outDir, const std::string& option) {
  const fs::path parent = target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw argError(option, "cannot create the folder " + quoted(outDir) + ": " + ec.message());
  for (int attempt = 0; attempt < 16; ++attempt) {
    fs::path p = parent / ("." + target.filename().string() + "." + kind + "-" + randomSuffix());
    if (fs::create_directory(p, ec)) return p;
    if (ec && ec != std::errc::file_exists)
      throw argError(option, "cannot write beside " + quoted(outDir) + ": " + ec.message());
  }
  throw argError(option, "cannot find a free temporary name beside " + quoted(outDir));
}

// Moves `fresh` to `target`. An existing target is exchanged in one step
// (renameat2 RENAME_EXCHANGE) where the file system can; otherwise it is renamed
// away first and put back if the second rename fails. The old folder ends up in
// `fresh`'s place and is deleted by the caller.
void swapInto(const fs::path& fresh, const fs::path& target, bool targetExists, const fs::path& outDir,
              const std::string& option, fs::path& oldOut) {
  std::error_code ec;
  if (!targetExists) {
    fs::rename(fresh, target, ec);
    if (ec) throw argError(option, "cannot create " + quoted(outDir) + ": " + ec.message());
    return;
  }
#ifdef RENAME_EXCHANGE
  if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    oldOut = fresh;
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw argError(option, "cannot replace " + quoted(outDir) + ": " + std::generic_category().message(errno));
#endif
  fs::path away = makeSibling(target, "old", outDir, option);
  fs::remove(away, ec);  // rename needs the name free
  fs::rename(target, away, ec);
  if (ec) throw argError(option, "cannot replace " + quoted(outDir) + ": " + ec.message());
  fs::rename(fresh, target, ec);
  if (ec) {
    std::error_code back;
    fs::rename(away, target, back);
    throw argError(option, "cannot replace " + quoted(outDir) + ": " + ec.message());
  }
  oldOut = away;
}

}  // namespace

void checkOutputFolder(const fs::path& outDir, const std::string& option) {
  if (outDir.empty()) throw argError(option, "needs a folder name, not an empty string");
  checkTarget(outDir, resolvedTarget(outDir), option, {});
}

void writeOutputsAtomically(const fs::path& outDir, const std::function<void(const fs::path&)>& write,
                            const std::string& option) {
  checkOutputFolder(outDir, option);
  const fs::path target = resolvedTarget(outDir);
  const fs::path tmp = makeSibling(target, "tmp", outDir, option);
  fs::path old;
  try {
    write(tmp);
    // Checked again just before the swap: the folder may have changed during the run.
    std::set<std::string> ours;
    std::error_code ec;
    for (fs::directory_iterator it(tmp, ec), end; !ec && it != end; it.increment(ec))
      ours.insert(it->path().filename().string());
    checkTarget(outDir, target, option, ours);
    swapInto(tmp, target, fs::exists(target, ec), outDir, option, old);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  if (!old.empty()) {
    std::error_code ec;
    fs::remove_all(old, ec);
    if (ec) std::cerr << "warning: could not delete the previous results in " << old.string() << ": " << ec.message() << "\n";
  }
}

bool ParsedArgs::has(const std::string& name) const {
  for (const auto& [k, v] : options)
    if (k == name) return true;
  return false;
}

std::string ParsedArgs::value(const std::string& name, const std::string& fallback) const {
  for (const auto& [k, v] : options)
    if (k == name) return v;
  return fallback;
}

ParsedArgs parseArgs(const Args& args, const std::vector<OptionSpec>& specs) {
  ParsedArgs out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a, val;
      auto eq = a.find('=');
      bool inlineValue = eq != std::string::npos;
      if (inlineValue) {
        name = a.substr(0, eq);
        val = a.substr(eq + 1);
      }
      const OptionSpec* spec = nullptr;
      for (const auto& s : specs)
        if (s.name == name) spec = &s;
      if (!spec) throw InputError({}, "unknown option '" + name + "'");
      if (!spec->takesValue && inlineValue) throw argError(name, "takes no value (got '" + val + "')");
      if (spec->takesValue && !inlineValue) {
        if (i + 1 >= args.size()) throw InputError({}, "option '" + name + "' needs a value");
        val = args[++i];
      }
      out.options.emplace_back(name, val);
    } else {
      out.positional.push_back(a);
    }
  }
  return out;
}

}  // namespace cl::cli
