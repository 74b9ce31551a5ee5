// The second-order correction of a piston's or a flap's stroke (wavemaker.order: 2;
// Schäffer 1996; the transfer functions in analytic/second_order.h). From the linear
// components X1(t) = sum_n X_n sin(w_n t - phase_n) = sum_n Re(xi_n e^{-i w_n t}),
// xi_n = i X_n e^{i phase_n} [m], the correction that cancels the spurious free waves
// at the sum and difference frequencies is
//   X2(t) = sum_{n <= m} Re(G+_nm xi_n xi_m e^{-i (w_n + w_m) t})
//         + sum_{w_n > w_m} Re(G-_nm xi_n conj(xi_m) e^{-i (w_n - w_m) t})   [m],
// every pair of the component band (the band already lies in [f_min, f_max]).
// The pair coefficients Q_p are computed once (O(M^2 J^2) for M components and J
// evanescent modes); an evaluation is O(M^2).
#pragma once

#include <complex>
#include <vector>

#include "nwt/bem/analytic/second_order.h"
#include "nwt/bem/waves/wave_spectrum.h"

namespace nwt::bem {

class SecondOrderPaddle {
 public:
  /// One term Re(q e^{-i omega t}) of X2: omega [rad/s] > 0, q [m].
  struct Term {
    double omega = 0.0;
    analytic::Complex q;
  };
  SecondOrderPaddle() = default;
  /// The pair terms of the components c (w > 0; equal frequencies are one self term).
  /// depth h [m], gravity g [m/s^2], J evanescent modes; arm [m]: 0 for a piston, else a
  /// flap's hinge depth below the still water (X1, X2 its strokes at the still-water level).
  SecondOrderPaddle(const std::vector<WaveComponent>& c, double depth, double gravity,
                    int evanescent = analytic::kSecondOrderEvanescentModes, double arm = 0.0);
  /// X2 [m], dX2/dt [m/s], d2X2/dt2 [m/s^2] at t [s] (before the ramps).
  void evaluate(double t, double& s, double& sd, double& sdd) const;
  const std::vector<Term>& terms() const { return terms_; }
  bool empty() const { return terms_.empty(); }

 private:
  std::vector<Term> terms_;
};

}  // namespace nwt::bem
