// Opening a capture in the GUI (SPEC section 10, docs/captures.md): the capture
// JSON (or a raw recording whose columns carry the conventional names) read and
// analysed by the core exactly as `contourlab-cli analyse` does, and the analysis
// handed to the plots as a RunOutput, so every plot, the ballbar view, the
// Results dock, the report and the exports show a capture like a run.
#pragma once

#include <QString>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "capture/analyse.h"
#include "capture/capture_file.h"
#include "runner/run_types.h"

namespace cl::gui {

struct ShownCapture {
  QString file;  // what was opened (the JSON, or the raw file)
  std::shared_ptr<const capture::LoadedCapture> capture;
  RunOutputPtr output;  // the analysis as a run's output; metrics as `analyse` writes them
  double readMs = 0.0, analyseMs = 0.0;
  bool synthesized = false;  // a raw file read with the conventional column names
  QString name() const;
  double durationS() const;
  std::size_t samples() const;
};

using ShownCapturePtr = std::shared_ptr<const ShownCapture>;

enum class CaptureKind {
  NotCapture,  // not a capture (a scenario JSON, a path file, unreadable)
  Description, // a capture JSON (an object with a "capture" object)
  Trace,       // our own trace.csv (header t,xr,yr,zr,x,y,z,...)
  Columns,     // CSV/TSV whose header holds t (or none), xr, yr, x, y by name
  Halscope,    // halscope's saved log ("# Sampling period is N ns")
  NeedsDescription  // a table whose columns cannot be guessed: a capture JSON is needed
};

// Looks at the first bytes of a file (cheap; safe on the GUI thread).
CaptureKind captureKind(const QString& file);
// Whether a dropped file opens as a capture rather than as a scenario or path.
inline bool opensAsCapture(CaptureKind k) { return k != CaptureKind::NotCapture && k != CaptureKind::NeedsDescription; }
// Why a raw file cannot be opened by itself (the status line and dialog say it).
QString needsDescriptionText(const QString& file);

// Reads and analyses; throws InputError (FILE:LINE:COL) for bad input, exactly as
// the CLI would report it. `stage` is called with "reading", "analysing",
// "preparing the plots" (from the calling thread).
ShownCapturePtr loadCapture(const QString& file, const std::function<void(const QString& stage)>& stage = {});

// The analysis as the plots take it (nearest points, drawn reference polyline).
std::shared_ptr<RunOutput> captureRunOutput(const capture::LoadedCapture& c, capture::Analysis an);

}  // namespace cl::gui
