// Prescribed wavemaker kinematics. The horizontal displacement at the still-water
// level is X(t) = r(t) s(t), s(t) = A sin(omega t) for the regular signal (else
// PaddleSignal, wave_signal.h: irregular, focused, file), with the ramp r(t) = S(t / T_r) (1 - S((t - t_stop) / T_r)),
// S(s) = 10 s^3 - 15 s^4 + 6 s^5 on [0, 1] (0 before, 1 after): a quintic smoothstep,
// so that the wavemaker's velocity and acceleration (and the pressure) stay continuous.
// A flap hinged at height l turns by theta(t) = atan(X(t) / (h - l)) (positive
// theta moves its top towards +x); a piston translates by X(t).
// With wavemaker.order 2 (piston only) X(t) = r(t) s(t) + r(t)^2 s2(t), s2 the
// second-order correction of the components (second_order_paddle.h): a quadratic
// term ramps in as the square of the ramp.
#pragma once

#include <Eigen/Core>

#include "nwt/bem/detail/isa_check.h"

#include "nwt/bem/tank_options.h"
#include "nwt/bem/second_order_paddle.h"
#include "nwt/bem/wave_signal.h"

namespace nwt::bem {

/// Rigid-boundary kinematics in the tank frame: the velocity of a boundary point
/// r is v + omega e_z x (r - p_ref), its acceleration a + alpha e_z x (r - p_ref)
/// - omega^2 (r - p_ref).
struct RigidMotion {
  Eigen::Vector2d p_ref{0, 0};  ///< [m] reference point
  Eigen::Vector2d v{0, 0};      ///< [m/s] velocity of the reference point
  Eigen::Vector2d a{0, 0};      ///< [m/s^2] its acceleration
  double omega = 0;             ///< [rad/s] angular velocity about z
  double alpha = 0;             ///< [rad/s^2] angular acceleration
  Eigen::Vector2d velocity(const Eigen::Vector2d& r) const {
    const Eigen::Vector2d d = r - p_ref;
    return v + omega * Eigen::Vector2d(-d.y(), d.x());
  }
  Eigen::Vector2d acceleration(const Eigen::Vector2d& r) const {
    const Eigen::Vector2d d = r - p_ref;
    return a + alpha * Eigen::Vector2d(-d.y(), d.x()) - omega * omega * d;
  }
};

/// The regular signal's amplitude A [m]: o.amplitude, or with o.wave_height = H > 0,
/// A = H / (2 H/S) with the Biesel transfer function H/S of the paddle at
/// omega = 2 pi o.frequency (paddleTransfer). Throws InputError("wavemaker.wave_height")
/// when amplitude > 0 is given too and differs from the derived value, or the frequency
/// is not > 0.
double regularAmplitude(const WavemakerOptions& o, double depth, double gravity);

/// The wavemaker's ramp r(t) = S(t / T_r) (1 - S((t - t_stop) / T_r)) (header) and its
/// first two rates [-, 1/s, 1/s^2]; T_r [s] >= 0 (0: a step), t_stop [s] (+inf: never).
void wavemakerRamp(double t, double ramp, double stop, double& r, double& rd, double& rdd);

/// Whether the paddle moves at all: a wavemaker (type not None) with a regular
/// amplitude or wave height > 0, or any other signal.
bool wavemakerMoves(const WavemakerOptions& o);

class Wavemaker {
 public:
  /// Validates the options (InputError, keys wavemaker.*: hinge_height in [0, depth),
  /// amplitude >= 0, ramp >= 0, frequency > 0 when moving, the signal's own keys,
  /// order 1 or 2, and 2 only for a piston and not a File signal) and builds the signal. depth h [m], gravity g [m/s^2] (for the dispersion relation).
  Wavemaker(const WavemakerOptions& o, double depth, double gravity);
  /// Ramp r(t) and its first two time derivatives [-, 1/s, 1/s^2].
  void ramp(double t, double& r, double& rd, double& rdd) const;
  /// X(t) [m], dX/dt [m/s], d2X/dt2 [m/s^2] at the still-water level (with order 2,
  /// the linear stroke plus the ramped second-order correction).
  void displacement(double t, double& X, double& Xd, double& Xdd) const;
  /// The linear part r(t) s(t) alone, and its rates (order 1: the same as displacement).
  void linearDisplacement(double t, double& X, double& Xd, double& Xdd) const;
  /// Flap angle theta [rad] and its rates (flap only).
  void angle(double t, double& th, double& thd, double& thdd) const;
  /// The same for a given stroke X [m] and its rates [m/s, m/s^2] at the still-water level
  /// (the prescribed one plus an active absorber's correction): theta = atan(X / (h - l)).
  void angleOf(double X, double Xd, double Xdd, double& th, double& thd, double& thdd) const;
  /// Kinematics of the moving part at time t.
  RigidMotion motion(double t) const;
  /// Kinematics of the moving part at the stroke X [m] and its rates [m/s, m/s^2].
  RigidMotion motionOf(double X, double Xd, double Xdd) const;
  /// Hinge point (flap) [m].
  Eigen::Vector2d hinge() const { return {0.0, -depth_ + o_.hinge_height}; }
  /// The options, with `amplitude` derived from `wave_height` (regularAmplitude).
  const WavemakerOptions& options() const { return o_; }
  /// The linear components of an irregular, focused or bichromatic signal (empty otherwise).
  const std::vector<WaveComponent>& components() const { return signal_.components(); }
  /// The second-order correction (empty unless wavemaker.order is 2).
  const SecondOrderPaddle& secondOrder() const { return order2_; }

 private:
  WavemakerOptions o_;
  double depth_;
  PaddleSignal signal_;
  SecondOrderPaddle order2_;
};

}  // namespace nwt::bem
