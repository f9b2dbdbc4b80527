// Reading what a real machine recorded (SPEC section 10): time, commanded and
// actual position per axis, optionally the drive input u. Four text formats:
//   csv        a header line of column names, then rows separated by ',', ';' or
//              TAB (taken from the header); columns by name or 0-based index;
//   halsampler LinuxCNC halsampler(1) output: whitespace-separated numbers, no
//              header, columns by index (with -t the first column is the sample
//              number; map it as "t" and it is scaled by sampling_time_s);
//   halscope   the data file halscope's "Save log" writes: line 1
//              "# Sampling period is N ns", line 2 the channel names separated by
//              ';', optionally "# Position: ..." and "# Scale: ..." lines, then one
//              row of ';'-separated values per sample (no time column: t = k N ns);
//   trace      our own trace.csv (core/io/results_io.h), columns by their names.
// Time stamps are kept as recorded (jitter is not resampled away); duplicates and
// gaps are warnings naming the line; NaN/inf values, a time that goes backwards and
// malformed rows are InputErrors at FILE:LINE:COL.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "util/error.h"

namespace cl::capture {

enum class Format { Csv, Halsampler, Halscope, Trace };

// The columns a capture may map, in this order.
enum Column { kT, kXr, kYr, kZr, kX, kY, kZ, kUx, kUy, kUz, kColumns };
// "t", "xr", ... as the capture file spells them.
std::string_view columnKey(int c);

struct ColumnRef {
  bool given = false;
  bool byIndex = false;
  int index = -1;
  std::string name;
  SourceLoc loc;  // where the capture JSON names it (for messages)
};

struct CaptureSpec {
  std::string file;  // the data file (already resolved against the capture JSON)
  Format format = Format::Csv;
  std::array<ColumnRef, kColumns> columns{};  // none given: the conventional names
  SourceLoc columnsLoc;                       // the "columns" object (or the capture)
  double lengthScale = 1.0;                   // file units -> mm
  double timeScale = 1.0;                     // file units -> s
  double samplingTime = 0.0;                  // s; 0 = not given
};

struct Warning {
  SourceLoc loc;
  std::string message;
};

struct CaptureData {
  std::string file;
  int naxes = 2;
  bool hasU = false;
  std::vector<double> t;  // s
  std::vector<double> ref[3], pos[3], u[3];  // mm, mm, drive units
  std::vector<int> line;                     // source line of each row (1-based)
  std::vector<Warning> warnings;             // at most kMaxWarnings, then a summary
  double nominalT = 0.0;                     // sampling_time_s, else the median step
  std::size_t size() const { return t.size(); }
  static constexpr std::size_t kMaxWarnings = 20;
};

// Parses the text of a data file (`spec.file` names it in messages).
CaptureData parseCapture(std::string_view text, const CaptureSpec& spec);
// Reads spec.file and parses it.
CaptureData readCapture(const CaptureSpec& spec);

}  // namespace cl::capture
