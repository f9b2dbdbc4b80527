#include "plant/zoh.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>

namespace cl::plant {

ZohDynamic zohDiscretise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * h;
  M.topRightCorner(n, m) = B * h;
  const Eigen::MatrixXd E = M.exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

int subStepCount(double T, double hMax) {
  // The tiny relative slack keeps 1e-3 / 12.5e-6 (= 80.00000000000001 in binary)
  // from becoming 81 sub-steps.
  const double q = T / hMax;
  return std::max(1, static_cast<int>(std::ceil(q * (1.0 - 1e-12))));
}

double subStepFor(double rate, double target) {
  double h = kBaseSubStep;
  for (int k = 0; k < 20 && rate * h > target; ++k) h *= 0.5;
  return h;
}

}  // namespace cl::plant
