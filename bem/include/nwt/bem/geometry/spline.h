// Cubic splines with not-a-knot end conditions, on strictly increasing knots.
// Used on the free surface (geometry x(s), y(s) and the potential Phi(s) over the
// chord-length parameter s), which also gives the tangential derivatives.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace nwt::bem {

/// f(s) piecewise cubic, C2, not-a-knot at both ends (n >= 4); n = 3 gives the
/// interpolating parabola and n = 2 the straight line. Knots s [any unit] must be
/// strictly increasing (NWT_ASSERT).
class CubicSpline {
 public:
  CubicSpline() = default;
  CubicSpline(const std::vector<double>& s, const std::vector<double>& f) { fit(s, f); }
  void fit(const std::vector<double>& s, const std::vector<double>& f);

  int size() const { return static_cast<int>(s_.size()); }
  /// Index k of the interval [s_k, s_{k+1}] holding s (clamped to the ends).
  int interval(double s) const;
  /// f, f' and f'' at s (extrapolated by the end cubics outside [s_0, s_{n-1}]).
  double value(double s) const { return eval(interval(s), s, 0); }
  double d1(double s) const { return eval(interval(s), s, 1); }
  double d2(double s) const { return eval(interval(s), s, 2); }
  /// The same on a known interval k (no search).
  double eval(int k, double s, int derivative) const;
  /// f and f' at s on interval k at once.
  void eval01(int k, double s, double& f, double& fp) const;
  /// Second derivatives at the knots (the spline's moments M_k).
  const std::vector<double>& moments() const { return m_; }
  const std::vector<double>& knots() const { return s_; }

 private:
  std::vector<double> s_, f_, m_;
};

/// The line integrals int x dy [m^2] and int x y dy [m^3] from pts.front() to pts.back()
/// along the not-a-knot cubic splines x(c), y(c) through `pts` over their chord length c,
/// as BoundaryMesh has a curved piece (5-point Gauss-Legendre per interval: exact for
/// both, of degree 5 and 8). A closed boundary's area is the sum of its pieces' int x dy.
void calcSplineMoments(const std::vector<Eigen::Vector2d>& pts, double& a, double& m);

}  // namespace nwt::bem
