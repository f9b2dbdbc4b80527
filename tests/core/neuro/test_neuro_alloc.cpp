// The controller allocates nothing per sample (issue 4: live tuning). Every heap
// allocation of this executable -- operator new, std containers, Eigen's dynamic
// matrices -- ends in malloc, which is counted here on glibc by interposing it
// (forwarding to glibc's own __libc_malloc). Under sanitizers, which own malloc,
// the test is skipped.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>

#include "control/neuro/neuro_controller.h"

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define CONTOURLAB_COUNT_MALLOC 1
#endif

#ifdef CONTOURLAB_COUNT_MALLOC
namespace {
std::atomic<long> gMallocs{0};
}
extern "C" void* __libc_malloc(std::size_t size) noexcept;
extern "C" void* malloc(std::size_t size) noexcept {
  gMallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

using namespace cl;
using namespace cl::neuro;

TEST(NeuroAlloc, NoAllocationPerSample) {
#ifndef CONTOURLAB_COUNT_MALLOC
  GTEST_SKIP() << "malloc cannot be counted in this build";
#else
  for (InputSet set : {InputSet::Paper, InputSet::Errors, InputSet::PaperErrors})
    for (SignMode mode : {SignMode::Fixed, SignMode::Estimated}) {
      NeuroSettings st;
      st.inputs = set;
      st.signMode = mode;
      st.delay = mode == SignMode::Fixed ? 1 : 7;
      st.hidden = 12;
      NeuroController c(st);
      const ContourControllerContext ctx{1e-3, 3, nullptr};
      c.reset(ctx, false);
      SampleState s;
      s.naxes = 3;
      ContourEstimate e;
      e.dir = Vec3(0, 0.6, 0.8);
      auto step = [&](int k) {
        s.k = k;
        s.t = k * 1e-3;
        s.ref = Vec3(0.01 * k, -0.02 * k, 0.005 * k);
        s.pos = s.ref - Vec3(0.03 * std::sin(0.01 * k), 0.02, -0.01);
        s.err = s.ref - s.pos;
        e.eps = 0.01 * std::cos(0.02 * k);
        s.lastInput = Vec3(1, 2, -1);
        return c.correct(s, e).output;
      };
      step(0);  // the first sample of a pass
      const long before = gMallocs.load();
      Vec3 sum = Vec3::Zero();
      for (int k = 1; k < 2000; ++k) sum += step(k);
      c.reset(ctx, true);  // a new pass keeps the buffers
      for (int k = 0; k < 500; ++k) sum += step(k);
      EXPECT_EQ(gMallocs.load() - before, 0) << inputSetName(set);
      EXPECT_TRUE(sum.allFinite());
    }
#endif
}
