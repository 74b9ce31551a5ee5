// Active absorption at the paddle (`wavemaker.absorption: active | both`, docs/waves.md
// "Active absorption at the paddle"): the paddle's stroke is corrected from the elevation
// measured at it, as wave laboratories do (Schäffer & Klopman 2000), so that a wave coming
// back from a body or the far wall leaves the tank instead of being re-reflected.
//
// In linear theory (analytic/active_absorption.h) the correction of the paddle's velocity
// U_c = K(w) r, r = eta_p - eta_0p, K = -1 / (G - E), absorbs every wave: eta_p the
// elevation at the paddle (the free surface's first node), eta_0p the elevation that the
// target motion makes there (its progressive and evanescent modes, per component, ramped
// like the paddle). K is complex and depends on w; the filter here is exact at the design
// frequency w0 = 2 pi wavemaker.frequency, causal, and passive, with three states z = [m, S, X_c]:
//   r_hp = r - m,                 dm/dt = r_hp / tau     (r high-passed: no mean, no drift)
//   U = alpha r_hp + beta S,      dS/dt = w0 (r_hp - S)  (a low-pass: the phase of K)
//   dX_c/dt = V_c = U                                     (the stroke correction)
// tau = kHighPassPeriods / wavemaker.frequency. Its gain is V_c / r = H (alpha + beta L),
// H = -i w / (-i w + 1/tau), L = w0 / (-i w + w0), and alpha, beta [1/s] are the real numbers
// that make it K(w0). The paddle moves by X(t) = X_0(t) + X_c, with the velocity X_0' + V_c
// and the acceleration X_0'' + dV_c/dt (dV_c/dt needs d eta_p / dt, which the Phi problem
// gives before the dPhi/dt problem uses it). Away from w0 the paddle reflects
// R(w) = |1 + K_f (G - E)| / |1 - K_f (G + E)|, K_f the filter's gain (reflection()); R <= 1
// exactly where Re K_f <= 0 (|num|^2 - |den|^2 = 4 G Re K_f), which one high-pass and a
// low-pass keep at every frequency (a second high-pass, on X_c, turns the phase by 180
// degrees at low frequencies and makes R > 1 there: a paddle that feeds a slow drift).

#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "nwt/bem/analytic/active_absorption.h"
#include "nwt/bem/tank_options.h"

namespace nwt::bem {

class Wavemaker;

class ActiveAbsorber {
 public:
  static constexpr int kStates = 3;                ///< m [m], S [m], X_c [m]
  static constexpr double kHighPassPeriods = 5.0;  ///< tau [periods of wavemaker.frequency]
  static constexpr int kEvanescentModes = 128;

  ActiveAbsorber() = default;
  /// Off unless o.wavemaker.absorption is Active or Both. Throws InputError
  /// ("wavemaker.absorption") for a wavemaker of type none or signal file (no target to
  /// subtract), a frequency <= 0, Active with an absorbing zone (absorber.length > 0: that
  /// is `both`) and Both without one.
  ActiveAbsorber(const TankOptions& o, const Wavemaker& wm);
  bool enabled() const { return enabled_; }
  int numStates() const { return enabled_ ? kStates : 0; }

  /// eta_0p [m] at time t [s], and its rate [m/s] in *rate when given.
  double targetElevation(double t, double* rate = nullptr) const;
  /// The stroke correction X_c [m] and its rate V_c [m/s] from the states z and the
  /// elevation at the paddle etaP [m], at t [s].
  void correction(double t, double etaP, const Eigen::Ref<const Eigen::VectorXd>& z, double& X, double& V) const;
  /// The states' rates dz (kStates) and the correction's acceleration dV_c/dt [m/s^2],
  /// given etaP [m] and its rate etaPRate [m/s].
  double rates(double t, double etaP, double etaPRate, const Eigen::Ref<const Eigen::VectorXd>& z,
               Eigen::Ref<Eigen::VectorXd> dz) const;

  /// The filter's gain V_c / r at omega [rad/s] (header), [1/s].
  std::complex<double> gain(double omega) const;
  /// The paddle's reflection coefficient at omega [rad/s] with this filter, linear theory [-].
  double reflection(double omega) const;
  double getAlpha() const { return alpha_; }  ///< [1/s]
  double getBeta() const { return beta_; }    ///< [1/s]
  double getTau() const { return tau_; }      ///< [s]

 private:
  bool enabled_ = false;
  double depth_ = 1, g_ = 9.81, arm_ = 0, ramp_ = 0, stop_ = 0;
  double alpha_ = 0, beta_ = 0, tau_ = 1, w0_ = 1;
  std::vector<double> omega_;                    ///< [rad/s] per component
  std::vector<std::complex<double>> elevation_;  ///< [m] (G + E)(-i w) xi per component: eta_0p = Re(sum e^{-iwt})
};

}  // namespace nwt::bem
