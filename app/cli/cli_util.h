// Shared helpers of the contourlab-cli subcommands.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "util/error.h"

namespace cl::cli {

using Args = std::vector<std::string>;

// Prints "error: ..." on stderr (one line) and returns exit code 2.
int fail(const std::string& formattedError);

// An error in a command-line argument: the option is its place, so the line reads
// "error: --out: 'res.txt' is a file, not a folder".
InputError argError(const std::string& option, const std::string& message);

// Checks up front (before a long run) that `outDir` can become the output folder of
// `option`: not empty, not a file, not the current folder or one above it, and, if it
// exists, holding only ContourLab results. Throws argError otherwise.
void checkOutputFolder(const std::filesystem::path& outDir, const std::string& option = "--out");

// Writes the output folder of a run as one unit: `write` fills a fresh temporary
// folder beside outDir; on success that folder takes outDir's place (an old outDir is
// swapped out atomically and deleted), so outDir holds exactly this run's files. On an
// exception the temporary folder is removed and an old outDir is left untouched.
// An existing outDir is replaced only if it holds nothing but ContourLab results
// (checkOutputFolder); errors name `option`.
void writeOutputsAtomically(const std::filesystem::path& outDir,
                            const std::function<void(const std::filesystem::path& tmpDir)>& write,
                            const std::string& option = "--out");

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
// Throws cl::InputError naming the option for unknown options or a missing value.
ParsedArgs parseArgs(const Args& args, const std::vector<OptionSpec>& specs);

}  // namespace cl::cli
