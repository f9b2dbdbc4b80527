#include "cutting/mlp.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "cutting/num_text.h"
#include "util/error.h"

namespace cl::cutting {

namespace {

constexpr double kTargetSpan = 0.8;  // targets fill [-0.8, 0.8] of the sigmoid's (-1, 1)

// eq 11 with x already divided by a: g(z) = 2 / (1 + e^-z) - 1 (= tanh(z / 2);
// exp is the cheaper of the two in glibc and this is the hot spot of training).
inline double sigm(double z) { return 2.0 / (1.0 + std::exp(-z)) - 1.0; }
// dg/dz = (1 - g^2) / 2
inline double sigmDeriv(double g) { return 0.5 * (1.0 - g * g); }

double uniform(std::mt19937_64& rng) {
  // mt19937_64's sequence is fixed by the standard; the distributions are not, so
  // the conversion to [0, 1) is done here to keep nets identical across libraries.
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::array<double, MlpModel::kInputs> rawInputs(const ModelInputs& in) { return {in.d, in.rd, in.ad, in.f, in.v}; }

void rangeOf(const std::vector<double>& v, double& centre, double& half, double span) {
  double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
  centre = 0.5 * (lo + hi);
  half = 0.5 * (hi - lo) / span;
  // A quantity that does not vary in the training set: keep it at 0 after scaling.
  if (!(half > 1e-12 * std::max(1.0, std::fabs(centre)))) half = std::max(1.0, std::fabs(centre));
}

}  // namespace

void checkOptions(const MlpOptions& o) {
  if (o.hidden < 1 || o.hidden > MlpModel::kMaxHidden)
    throw InputError({}, "hidden neurons must be in [1, " + std::to_string(MlpModel::kMaxHidden) + "] (got " +
                             std::to_string(o.hidden) + ")");
  if (!(o.eta > 0.0) || !std::isfinite(o.eta)) throw InputError({}, "learning rate must be > 0 (got " + numText(o.eta) + ")");
  // Without the gradient, eq 23 is the recursion d(t) = a1 d(t-1) + a2 d(t-2); it
  // dies out (roots of z^2 - a1 z - a2 inside the unit circle) iff |a2| < 1 and
  // |a1| < 1 - a2.
  if (!std::isfinite(o.alpha1) || !std::isfinite(o.alpha2) || !(std::fabs(o.alpha2) < 1.0) ||
      !(std::fabs(o.alpha1) < 1.0 - o.alpha2))
    throw InputError({}, "momentum terms need |alpha2| < 1 and |alpha1| < 1 - alpha2 (got " + numText(o.alpha1) +
                             ", " + numText(o.alpha2) + ")");
  if (!(o.slopeInit > 0.0) || !std::isfinite(o.slopeInit))
    throw InputError({}, "sigmoid slope must be > 0 (got " + numText(o.slopeInit) + ")");
  if (o.maxEpochs < 1) throw InputError({}, "epochs must be >= 1 (got " + std::to_string(o.maxEpochs) + ")");
}

MlpModel::MlpModel(const MlpOptions& opt, const std::vector<FitSample>& samples) : hidden_(opt.hidden) {
  checkOptions(opt);
  if (samples.empty()) throw InputError({}, "a neural-network fit needs at least one test");
  for (std::size_t i = 0; i < kInputs; ++i) {
    std::vector<double> v;
    for (const auto& s : samples) v.push_back(rawInputs(s.in)[i]);
    rangeOf(v, inCentre_[i], inHalf_[i], 1.0);
  }
  std::vector<double> kt, kr;
  for (const auto& s : samples) {
    kt.push_back(s.k.ktNmm2);
    kr.push_back(s.k.kr);
  }
  rangeOf(kt, outCentre_[0], outHalf_[0], kTargetSpan);
  rangeOf(kr, outCentre_[1], outHalf_[1], kTargetSpan);

  // Section 4.2: the initial weights are random numbers.
  std::mt19937_64 rng(opt.seed);
  auto h = static_cast<std::size_t>(hidden_);
  auto draw = [&](std::size_t n) {
    std::vector<double> v(n);
    for (double& x : v) x = uniform(rng) - 0.5;
    return v;
  };
  w1_ = draw(h * kInputs);
  th1_ = draw(h);
  w2_ = draw(kOutputs * h);
  th2_ = draw(kOutputs);
  a1_.assign(h, opt.slopeInit);
  a2_.assign(kOutputs, opt.slopeInit);
}

void MlpModel::scaleInputs(const ModelInputs& in, double* x) const {
  auto raw = rawInputs(in);
  for (std::size_t i = 0; i < kInputs; ++i) x[i] = (raw[i] - inCentre_[i]) / inHalf_[i];
}

Coefficients MlpModel::predict(const ModelInputs& in) const {
  double x[kInputs];
  scaleInputs(in, x);
  std::array<double, kMaxHidden> o1;  // on the stack: predict() must not allocate
  const auto h = static_cast<std::size_t>(hidden_);
  for (std::size_t j = 0; j < h; ++j) {
    double u = th1_[j];
    for (std::size_t i = 0; i < kInputs; ++i) u += w1_[j * kInputs + i] * x[i];  // eq 9
    o1[j] = sigm(u / a1_[j]);                                                     // eqs 10-11
  }
  double out[kOutputs];
  for (std::size_t k = 0; k < kOutputs; ++k) {
    double u = th2_[k];
    for (std::size_t j = 0; j < h; ++j) u += w2_[k * h + j] * o1[j];  // eq 12
    out[k] = sigm(u / a2_[k]);                                        // eq 13
  }
  return Coefficients{outCentre_[0] + outHalf_[0] * out[0], outCentre_[1] + outHalf_[1] * out[1]};
}

MlpTrainReport MlpModel::train(const std::vector<FitSample>& samples, const MlpOptions& opt) {
  using Mat = Eigen::MatrixXd;
  using RowMap = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
  using VecMap = Eigen::Map<Eigen::VectorXd>;
  checkOptions(opt);
  if (samples.empty()) throw InputError({}, "a neural-network fit needs at least one test");
  const auto h = static_cast<Eigen::Index>(hidden_);
  const auto np = static_cast<Eigen::Index>(samples.size());

  // Scaled inputs and targets, one column per test.
  Mat X(kInputs, np), T(kOutputs, np);
  for (Eigen::Index p = 0; p < np; ++p) {
    const FitSample& s = samples[static_cast<std::size_t>(p)];
    double x[kInputs];
    scaleInputs(s.in, x);
    for (Eigen::Index i = 0; i < kInputs; ++i) X(i, p) = x[i];
    T(0, p) = (s.k.ktNmm2 - outCentre_[0]) / outHalf_[0];
    T(1, p) = (s.k.kr - outCentre_[1]) / outHalf_[1];
  }
  RowMap W1(w1_.data(), h, kInputs), W2(w2_.data(), kOutputs, h);
  VecMap th1(th1_.data(), h), a1(a1_.data(), h), th2(th2_.data(), kOutputs), a2(a2_.data(), kOutputs);

  // Gradients and the two previous changes of every parameter (eqs 23-24); the
  // slopes change in ln(a) so that they stay positive.
  struct Block {
    double* value;
    Eigen::Index size;
    bool logScale;
    Eigen::VectorXd grad, d1, d2;
  };
  std::array<Block, 6> blocks = {Block{w1_.data(), h * kInputs, false, {}, {}, {}},
                                 Block{th1_.data(), h, false, {}, {}, {}},
                                 Block{a1_.data(), h, true, {}, {}, {}},
                                 Block{w2_.data(), kOutputs * h, false, {}, {}, {}},
                                 Block{th2_.data(), kOutputs, false, {}, {}, {}},
                                 Block{a2_.data(), kOutputs, true, {}, {}, {}}};
  for (auto& b : blocks) {
    b.grad = Eigen::VectorXd::Zero(b.size);
    b.d1 = b.grad;
    b.d2 = b.grad;
  }
  // Work arrays of the whole batch, allocated once.
  Mat U1(h, np), O1(h, np), D1(h, np), U2(kOutputs, np), O2(kOutputs, np), D2(kOutputs, np);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> gW1(h, kInputs), gW2(kOutputs, h);

  auto sigmoid = [](const auto& z) { return 2.0 / (1.0 + (-z).exp()) - 1.0; };  // eq 11
  MlpTrainReport rep;
  int nextLog = 1;
  for (int epoch = 1; epoch <= opt.maxEpochs; ++epoch) {
    // Forward pass, eqs 9-13, all tests at once.
    U1.noalias() = W1 * X;
    U1.colwise() += th1;
    O1 = sigmoid(U1.array().colwise() / a1.array());
    U2.noalias() = W2 * O1;
    U2.colwise() += th2;
    O2 = sigmoid(U2.array().colwise() / a2.array());
    // eq 17: delta = dJ/dU = (O - T) f'(U), f'(U) = (1 - O^2) / (2 a) for eq 11.
    D2 = (O2 - T).array() * (1.0 - O2.array().square()) * 0.5;
    D2.array().colwise() /= a2.array();
    double sse = (O2 - T).squaredNorm();
    // eqs 19-20: back-propagate through the output weights.
    D1.noalias() = W2.transpose() * D2;
    D1.array() *= (1.0 - O1.array().square()) * 0.5;
    D1.array().colwise() /= a1.array();
    gW1.noalias() = D1 * X.transpose();
    gW2.noalias() = D2 * O1.transpose();
    blocks[0].grad = Eigen::Map<const Eigen::VectorXd>(gW1.data(), h * kInputs);
    blocks[1].grad = D1.rowwise().sum();
    blocks[2].grad = -(D1.array() * U1.array()).rowwise().sum();  // dJ/d ln a = -delta U
    blocks[3].grad = Eigen::Map<const Eigen::VectorXd>(gW2.data(), kOutputs * h);
    blocks[4].grad = D2.rowwise().sum();
    blocks[5].grad = -(D2.array() * U2.array()).rowwise().sum();

    // Batch update with the mean gradient (so eta does not depend on the number
    // of tests) and the two-step momentum of eqs 23-24.
    const double scale = opt.eta / static_cast<double>(np);
    for (auto& b : blocks) {
      if (b.logScale && !opt.learnSlope) continue;
      VecMap v(b.value, b.size);
      b.d2.swap(b.d1);  // d2 <- d(t-1); d1 is overwritten with d(t) below
      b.d1 = -scale * b.grad + opt.alpha1 * b.d2 + opt.alpha2 * b.d1;
      if (b.logScale) v.array() *= b.d1.array().exp();
      else v += b.d1;
    }
    double rms = std::sqrt(sse / static_cast<double>(np * kOutputs));
    rep.epochs = epoch;
    rep.finalRms = rms;
    if (epoch == nextLog) {
      rep.history.push_back(rms);
      rep.historyEpochs.push_back(epoch);
      nextLog *= 2;
    }
    if (!std::isfinite(rms)) break;
    if (rms < opt.targetRms) {
      rep.converged = true;
      break;
    }
  }
  if (rep.historyEpochs.empty() || rep.historyEpochs.back() != rep.epochs) {
    rep.history.push_back(rep.finalRms);
    rep.historyEpochs.push_back(rep.epochs);
  }
  return rep;
}

MlpModel fitMlp(const std::vector<FitSample>& samples, const MlpOptions& opt, MlpTrainReport* report) {
  MlpModel net(opt, samples);
  MlpTrainReport r = net.train(samples, opt);
  if (report) *report = std::move(r);
  return net;
}

}  // namespace cl::cutting
