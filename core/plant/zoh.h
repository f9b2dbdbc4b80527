// Exact zero-order-hold discretisation of a linear, time-invariant model
//   z' = A z + B w,  w held constant over a period h,
// giving z(h) = Phi z(0) + Gamma w with Phi = e^{A h}, Gamma = int_0^h e^{A s} ds B.
// Both come from one matrix exponential of the augmented matrix [[A, B], [0, 0]] h
// (Van Loan's block form), so integrators and repeated eigenvalues need no special case.
#pragma once

#include <Eigen/Core>

namespace cl::plant {

struct ZohDynamic {
  Eigen::MatrixXd phi;
  Eigen::MatrixXd gamma;
};
// Computed once per sampling period; cost is irrelevant (a 5x5 exponential).
ZohDynamic zohDiscretise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h);

template <int N, int M>
struct Zoh {
  Eigen::Matrix<double, N, N> phi = Eigen::Matrix<double, N, N>::Identity();
  Eigen::Matrix<double, N, M> gamma = Eigen::Matrix<double, N, M>::Zero();

  static Zoh make(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, M>& B,
                  double h) {
    ZohDynamic d = zohDiscretise(A, B, h);
    Zoh z;
    z.phi = d.phi;
    z.gamma = d.gamma;
    return z;
  }
  Eigen::Matrix<double, N, 1> apply(const Eigen::Matrix<double, N, 1>& state,
                                    const Eigen::Matrix<double, M, 1>& input) const {
    return phi * state + gamma * input;
  }
};

// The number of fixed internal sub-steps for one period T: the smallest n with
// T / n <= hMax. hMax is chosen by each plant from its own time constants only
// (never from T); the base size 12.5 us divides every usual sampling period
// (1, 0.5, 0.25, 0.2, 0.1 ms ...), so the sub-step grids of different T coincide.
int subStepCount(double T, double hMax);
inline constexpr double kBaseSubStep = 12.5e-6;  // s

// Largest kBaseSubStep / 2^k with rate * h <= target (rate in 1/s), never below
// kBaseSubStep / 2^20. Keeps every sub-step well resolved for the plant's fastest mode.
double subStepFor(double rate, double target);

}  // namespace cl::plant
