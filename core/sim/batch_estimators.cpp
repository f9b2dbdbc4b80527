#include "sim/batch_estimators.h"

#include <algorithm>
#include <cmath>

namespace cl::sim {

void runBatchEstimators(const Scenario& s, const BatchInput& in, std::vector<Trace::Model>& models,
                        std::vector<Metrics::EstimatorScore>& scores) {
  models.resize(s.compareEstimators.size());
  const std::vector<double>& real = *in.epsRealSigned;
  const std::vector<char>* counted = in.counted;
  for (std::size_t i = 0; i < s.compareEstimators.size(); ++i) {
    const std::string& name = s.compareEstimators[i];
    const ModelDesc* d = findModel(estimatorDescs(), name);
    ParamValues pv = (name == s.estimator) ? s.estimatorParams : defaultValues(*d);
    auto e = makeEstimator(ModelConfig{name, pv});
    e->reset(in.context);
    models[i].name = name;
    e->runBatch(in.view, models[i].eps);
    Metrics::EstimatorScore sc;
    sc.name = name;
    const std::vector<double>& eps = models[i].eps;
    for (std::size_t k = 0; k < in.view.n; ++k) {
      if (counted && !(*counted)[k]) continue;
      const double diff = eps[k] - real[k];
      sc.peakDiff = std::max(sc.peakDiff, std::fabs(diff));
      sc.iseDiff += diff * diff;
    }
    scores.push_back(sc);
  }
}

}  // namespace cl::sim
