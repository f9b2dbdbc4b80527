#include "cli_util.h"

#include <iostream>
#include <random>

#include "util/error.h"

namespace cl::cli {

int fail(const std::string& formattedError) {
  std::string line = formattedError;
  for (char& c : line)
    if (c == '\n') c = ' ';
  if (line.rfind("error: ", 0) != 0) line = "error: " + line;
  std::cerr << line << std::endl;
  return 2;
}

void writeOutputsAtomically(const std::filesystem::path& outDir,
                            const std::function<void(const std::filesystem::path&)>& write) {
  namespace fs = std::filesystem;
  fs::path parent = outDir.has_parent_path() ? outDir.parent_path() : fs::path(".");
  if (!parent.empty() && !fs::exists(parent)) fs::create_directories(parent);
  std::random_device rd;
  fs::path tmp = parent / (".contourlab-tmp-" + std::to_string(rd()));
  fs::create_directories(tmp);
  try {
    write(tmp);
    fs::create_directories(outDir);
    for (const auto& e : fs::directory_iterator(tmp)) {
      fs::path dst = outDir / e.path().filename();
      std::error_code ec;
      fs::remove(dst, ec);
      fs::rename(e.path(), dst);
    }
    fs::remove_all(tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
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
