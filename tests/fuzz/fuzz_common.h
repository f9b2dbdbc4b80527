// Shared by the fuzz targets (libFuzzer, preset "fuzz") and by the regression driver
// that replays their findings in the ordinary test suite (regression_main.cpp).
// A target feeds one input through the same core calls as the CLI. Bad input must
// end in a located cl::InputError (or UnstableError for a diverging run); any other
// exception is what the user would see as "internal error:" and is a finding, so it
// aborts. Crashes, hangs (-timeout) and memory runaways (-rss_limit_mb) are findings
// by themselves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "util/error.h"

namespace cl::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

template <class F>
void guarded(const char* what, F&& f) {
  try {
    f();
  } catch (const cl::InputError& e) {
    // The contract for bad input: a message with a place (checked loosely: not empty).
    if (e.formatted().size() <= 7) {
      std::fprintf(stderr, "fuzz %s: InputError without a message\n", what);
      std::abort();
    }
  } catch (const cl::UnstableError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz %s: %s escaped: %s\n", what, typeid(e).name(), e.what());
    std::abort();
  }
}

}  // namespace cl::fuzz
