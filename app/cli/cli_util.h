// Shared helpers of the contourlab-cli subcommands.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace cl::cli {

using Args = std::vector<std::string>;

// Prints "error: ..." on stderr (one line) and returns exit code 2.
int fail(const std::string& formattedError);

// Writes files into `outDir` all or nothing: `write` fills a fresh temporary
// folder next to outDir; on success the files are moved into outDir (created if
// needed); on an exception the temporary folder is removed and nothing is left
// behind. Returns the list of written files.
void writeOutputsAtomically(const std::filesystem::path& outDir,
                            const std::function<void(const std::filesystem::path& tmpDir)>& write);

// Option parsing: "--name value" and "--flag". Unknown options are errors.
struct OptionSpec {
  std::string name;  // "--out"
  bool takesValue = true;
};
struct ParsedArgs {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> options;  // in order
  bool has(const std::string& name) const;
  std::string value(const std::string& name, const std::string& fallback = {}) const;
};
// Throws cl::InputError (no place) for unknown options or a missing value.
ParsedArgs parseArgs(const Args& args, const std::vector<OptionSpec>& specs);

}  // namespace cl::cli
