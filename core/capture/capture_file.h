// The capture file (SPEC section 10): a JSON description of a recording,
//   {"name", "capture": {"file", "format", "columns", "units", "time_units",
//    "sampling_time_s"}, "path"?, "axes"?, "compare_estimators"?, "commanded_path"?}
// read with located errors, and the recording it points to read as well.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capture/capture_reader.h"
#include "geometry/curve.h"
#include "sim/scenario.h"
#include "util/json_doc.h"

namespace cl::capture {

struct LoadedCapture {
  std::string name;
  std::string fileName;  // the capture JSON
  std::string baseDir;   // its folder
  CaptureSpec spec;
  CaptureData data;
  Json path;  // the commanded geometry as written; null when absent
  std::shared_ptr<const geo::Curve> curve;  // built from `path`; null when absent
  SourceLoc pathLoc;
  bool spline = false;  // commanded_path "spline": interpolate the commanded samples
  // axes.<a>: controller (and plant, imperfections when given); empty without "axes".
  std::vector<AxisSpec> axes;
  std::vector<bool> axisHasPlant;
  std::vector<std::string> compareEstimators;
  std::shared_ptr<JsonDoc> doc;
};

LoadedCapture readCaptureFile(const std::string& fileName);
LoadedCapture readCaptureDoc(std::shared_ptr<JsonDoc> doc);

}  // namespace cl::capture
