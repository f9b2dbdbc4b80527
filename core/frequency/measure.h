// Measured frequency response, as SINUMERIK or Fagor measure it on a machine: an
// excitation added to one axis's controller output while the loop holds position,
// the response recorded, and the loop estimated from the spectra.
//
// The run is the full nonlinear axis of the simulator (sim::AxisRuntime: the plant
// with friction, saturation, backlash and the encoder, and the axis's own
// controller), closed exactly as sim::ControlStep closes it: u_k from the position
// measured at kT, plus the excitation w_k, held over the period. The other axes and
// the contour controller are not involved (a per-axis measurement with the others at
// rest). The estimator is a plain function of sample vectors, so a capture that
// holds an excitation runs through it the same way.
//
// With the excitation w at the plant input, the controller output u_c = -C y and the
// plant input u = u_c + w:  u = S w,  u_c = -L S w, so
//   L = -S_{w u_c} / S_{w u},  S = S_{w u} / S_{w w},  T = 1 - S
// (cross spectra with the excitation as the reference, so noise on y does not bias
// the estimate). Coherence gamma^2 = |S_xy|^2 / (S_xx S_yy) of w -> u_c (the loop's
// answer to the excitation) tells where the response is linear and the estimate reliable (1 on a linear plant).
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

#include "sim/scenario.h"

namespace cl::freq {

// Welch averaging: segments of `segment` samples advancing by segment - overlap,
// after dropping the first `skip` samples (the transient). With a periodic
// excitation whose period is the segment and a rectangular window the estimate is
// exact at every excited bin of a linear system; `hann` suits other signals.
struct WelchOptions {
  std::size_t segment = 1024;
  std::size_t overlap = 0;
  std::size_t skip = 0;
  bool hann = false;
};

struct CrossSpectrum {
  std::vector<double> fHz;                // bins 1 .. segment/2
  std::vector<double> sxx, syy;           // auto spectra (unscaled sums)
  std::vector<std::complex<double>> sxy;  // conj(X) Y summed over segments
  std::size_t segments = 0;
};
// Throws std::invalid_argument for mismatched sizes or too few samples for one segment.
CrossSpectrum crossSpectrum(const std::vector<double>& x, const std::vector<double>& y, double T,
                            const WelchOptions& opt);

struct Response {
  std::vector<double> fHz;
  std::vector<std::complex<double>> H;
  std::vector<double> coherence;  // gamma^2 in [0, 1]
  std::vector<double> power;      // the input's auto spectrum at the bin (for masking)
};
// H1 estimate of y over x: S_xy / S_xx, with the coherence of x and y.
Response estimateTransfer(const std::vector<double>& x, const std::vector<double>& y, double T,
                          const WelchOptions& opt);

// A recording excited through its commanded position r (a capture of a chirp or PRBS
// on the setpoint, as a machine's own measurement function makes it): the closed loop
// T = S_ry / S_rr (commanded -> actual) and, when the drive input u was recorded, the
// plant by the indirect method G = S_ry / S_ru, unbiased by noise fed back through the
// controller since both spectra are taken against r. Coherence of r -> y.
struct RecordedResponse {
  std::vector<double> fHz;
  std::vector<std::complex<double>> T, G;  // G empty without u
  std::vector<double> coherence;
  std::vector<double> power;  // of r
};
RecordedResponse estimateRecorded(const std::vector<double>& r, const std::vector<double>& y,
                                  const std::vector<double>* u, double T, const WelchOptions& opt);

// The loop from an excitation at the plant input: L, S and T as above.
struct LoopResponse {
  std::vector<double> fHz;
  std::vector<std::complex<double>> L, S, Tc;
  std::vector<double> coherence;  // of w -> u_c
  std::vector<double> power;      // of w
};
LoopResponse estimateLoop(const std::vector<double>& w, const std::vector<double>& uc, const std::vector<double>& u,
                          double T, const WelchOptions& opt);

// Excitations, `periods` repetitions of one period of `periodSamples` samples.
// Linear-frequency chirp from f0 to f1 (Hz) over each period, amplitude amp.
std::vector<double> chirpExcitation(std::size_t periodSamples, std::size_t periods, double T, double f0Hz,
                                    double f1Hz, double amp);
// Maximum-length PRBS of order n (period 2^n - 1 samples, n in 3..20), +-amp.
std::vector<double> prbsExcitation(int order, std::size_t periods, double amp);

// One axis in closed loop holding position 0, w added to the controller output.
struct AxisRecording {
  std::vector<double> w, uc, u, y;  // excitation, controller output, applied input, measured position
};
AxisRecording runExcitedAxis(const Scenario& s, int index, const std::vector<double>& w);

}  // namespace cl::freq
