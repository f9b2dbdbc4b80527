#include "estimate/contour_estimator.h"

namespace cl {

SampleState TraceView::sample(std::size_t k) const {
  SampleState s;
  fill(k, s);
  return s;
}

}  // namespace cl
