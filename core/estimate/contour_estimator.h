// Contour-error models (seed 001 section III-IV, seed 002 section 2).
//
// Sign convention (SPEC section 9): the estimate follows eps = e . n with
// e = reference - tool and n the left normal of the path, i.e. it is positive when
// the tool is right of the direction of travel in XY. `dir` holds the direction
// gains (K_rx, K_ry[, K_rz]) of seed 001 Table 1 that a cross-coupled controller
// uses to split its correction among the axes.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "estimate/sample.h"
#include "util/param.h"

namespace cl {

struct ContourEstimate {
  double eps = 0.0;            // signed contour-error estimate, mm
  Vec3 dir = Vec3::Zero();     // direction gains K_r (seed 001 Table 1)
  Vec3 vec = Vec3::Zero();     // estimated error vector tool -> path where the model has one
};

struct EstimatorContext {
  const geo::Curve* curve = nullptr;  // the true path
  double T = 1e-3;
  int naxes = 2;
  // All reference knot points of the run and their curve parameters. A causal
  // estimator reads only indices <= the current sample's k.
  const std::vector<Vec3>* knots = nullptr;
  const std::vector<double>* knotU = nullptr;
};

class ContourEstimator {
 public:
  virtual ~ContourEstimator() = default;
  virtual std::string_view name() const = 0;
  // Whether the model handles 3-D paths: what its row in estimatorTable() says.
  virtual bool supports3D() const;
  virtual void reset(const EstimatorContext& ctx) = 0;
  virtual ContourEstimate update(const SampleState& s) = 0;
  // Evaluates a finished run in one call (after reset()); eps.size() == trace.n.
  // Implementations loop over their own non-virtual update (see EstimatorBase).
  virtual void runBatch(const TraceView& trace, std::vector<double>& eps) = 0;
};

// Implements runBatch() by calling Derived::estimate() without virtual dispatch.
// Each model's .cpp instantiates it explicitly (and its header declares that with
// `extern template`), so that estimate() is inlined into the batch loop.
template <class Derived>
class EstimatorBase : public ContourEstimator {
 public:
  ContourEstimate update(const SampleState& s) final { return self().estimate(s); }
  void runBatch(const TraceView& trace, std::vector<double>& eps) final {
    eps.resize(trace.n);
    SampleState s;
    for (std::size_t k = 0; k < trace.n; ++k) {
      trace.fill(k, s);
      eps[k] = self().estimate(s).eps;
    }
  }

 private:
  Derived& self() { return static_cast<Derived&>(*this); }
};

using EstimatorFactory = std::unique_ptr<ContourEstimator> (*)(const ParamValues&);
// One row of the registry: an estimator is its own .h/.cpp plus this row.
struct EstimatorEntry {
  const ModelDesc* desc;
  EstimatorFactory make;
  bool supports3D = false;  // handles 3-D paths (else 2-D only, XY)
};
// The one table of estimators: tangent, circle, velocity, vector_estimate,
// knot_point, parametric.
const std::vector<EstimatorEntry>& estimatorTable();
// The row of `name`, or nullptr.
const EstimatorEntry* findEstimator(std::string_view name);
// "tangent, vector_estimate, knot_point or parametric": the 3-D capable ones, for messages.
std::string estimators3DList();
std::vector<const ModelDesc*> estimatorDescs();
std::unique_ptr<ContourEstimator> makeEstimator(const ModelConfig& cfg);

}  // namespace cl
