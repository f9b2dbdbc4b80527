// Reading a plant's ParamValues: every default comes from the model's ModelDesc
// (declared once), so values built in code may leave keys out.
#pragma once

#include "util/param.h"

namespace cl::plant {

inline ParamValues withDefaults(const ParamValues& values, const ModelDesc& desc) {
  ParamValues out = defaultValues(desc);
  for (const auto& [k, x] : values.numbers()) out.set(k, x);
  for (const auto& [k, s] : values.texts()) out.setText(k, s);
  return out;
}

}  // namespace cl::plant
