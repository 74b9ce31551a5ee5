// Viscous roll damping of a 2D hull section, per metre of length, at zero forward speed:
// the components of Ikeda's method that potential flow does not have (the wave part is the
// BEM's own). Every formula below is a published empirical one; units SI, per metre.
//
// Sources:
//  [I78]  Ikeda, Y., Himeno, Y. & Tanaka, N. (1978) "On eddy making component of roll damping
//         force on naked hull", J. Soc. Naval Arch. Japan 142 (Univ. Osaka Pref., Dept. of Naval
//         Arch., Report 00403); restated in Himeno, Y. (1981) "Prediction of ship roll damping -
//         state of the art", Univ. Michigan NAME Report 239, and in ITTC Recommended Procedure
//         7.5-02-07-04.5 (2011), "Numerical estimation of roll damping", section 2.2.4.
//  [I93]  Ikeda, Y., Fujiwara, T. & Katayama, T. (1993) "Roll damping of a sharp-cornered barge
//         and roll control by a new-type stabilizer", Proc. 3rd ISOPE, Singapore.
//  [K58]  Kato, H. (1958) "On the frictional resistance to the rolling of ships", J. Soc. Naval
//         Arch. Japan 102, 115-122; as restated in [Himeno 1981] and ITTC 7.5-02-07-04.5 2.2.3.
//  [L29]  Lewis, F. M. (1929) "The inertia of the water surrounding a vibrating ship", Trans.
//         SNAME 37: the two-parameter conformal map of a section, z = M (zeta + a1/zeta + a3/zeta^3).
//
// Notation: B the beam [m] and d the draft [m] of the section at the still waterline O,
// H0 = B / (2 d), sigma = A / (B d) the area coefficient (A the submerged area [m^2]), R the
// bilge radius [m], OG the depth of the roll axis G below O [m] (positive when G is below the
// waterline, as in [I78]), phi the roll angle [rad].
//
// Eddy making [I78], exactly quadratic in the roll rate (no linearisation in the time domain):
//   M_E = -B2E phi' |phi'|,   B2E = rho d^4 C_R / 2   [N m s^2/rad^2 per metre];
// its equivalent linear damping at amplitude phi_a and frequency w is (8 / 3 pi) w phi_a B2E
// = (4 / 3 pi) rho d^4 w phi_a C_R, the form in which [I78] gives it.
#pragma once

namespace nwt::bem::analytic {

/// Lewis-form coefficients of a section [L29]: the map z = M (zeta + a1/zeta + a3/zeta^3) of
/// the unit circle onto a contour of half-beam M (1 + a1 + a3) and draft M (1 - a1 + a3) and
/// area coefficient sigma:
///   C1 = 3 + 4 sigma / pi + (1 - 4 sigma / pi) ((H0 - 1) / (H0 + 1))^2,
///   a3 = (-C1 + 3 + sqrt(9 - 2 C1)) / C1,   a1 = (1 + a3) (H0 - 1) / (H0 + 1),
///   M = B / (2 (1 + a1 + a3)) [m].
struct LewisForm {
  double a1 = 0.0, a3 = 0.0;  ///< [-]
  double M = 0.0;             ///< scale [m]
};
/// Throws InputError("sigma") when no Lewis form of (H0, sigma) exists: 9 - 2 C1 < 0, or the
/// half contour is re-entrant: it folds (its Jacobian H(psi) below, |dz/dzeta|^2 / M^2 on the
/// contour, vanishes for some psi in [0, pi/2]), crosses the centre line or rises above the
/// waterline; InputError("beam"/"draft") for B, d not > 0.
LewisForm lewisForm(double beam, double draft, double sigma);

/// Distance [m] from the origin O (the waterline's centre) of the Lewis contour point at the
/// angle psi [rad] from the keel: M sqrt(((1 + a1) sin psi - a3 sin 3psi)^2 +
/// ((1 - a1) cos psi + a3 cos 3psi)^2); psi = 0 is the keel, psi = pi/2 the waterline.
double lewisRadius(const LewisForm& f, double psi);

/// The pressure coefficient behind the separation point [I78]:
///   C_P = (0.87 e^-gamma - 4 e^(-0.187 gamma) + 3) / 2  [-], with C_P -> 3/2 as gamma -> inf,
/// gamma >= 0 the ratio of the greatest to the mean velocity on the hull.
double ikedaPressureCoefficient(double gamma);

/// The round-bilge eddy-making coefficient of [I78] and its parts.
struct RoundBilgeEddy {
  double C_R = 0.0;            ///< eddy-making coefficient [-]
  double r_max = 0.0;          ///< greatest distance of the Lewis contour from O [m]
  double psi = 0.0;            ///< its angle from the keel [rad]
  double gamma = 0.0;          ///< velocity increment ratio [-]
  double C_P = 0.0;            ///< pressure coefficient [-]
  double f1 = 0.0, f2 = 0.0, f3 = 0.0;  ///< [-]
  LewisForm lewis;
};
/// [I78] (Himeno 1981, ITTC 7.5-02-07-04.5 eqs. for B_E0):
///   C_R = (r_max/d)^2 C_P [ (1 - f1 R/d)(1 - OG/d - f1 R/d) + f2 (H0 - f1 R/d)^2 ],
///   f1 = (1 + tanh(20 sigma - 14)) / 2,
///   f2 = (1 - cos(pi sigma)) / 2 - 1.5 (1 - exp(-5 (1 - sigma))) sin^2(pi sigma),
///   f3 = 1 + 4 exp(-1.65e5 (1 - sigma)^2),
///   gamma = sqrt(pi) f3 / (2 d (1 - OG/d) sqrt(H0' sigma')) (r_max + (2 M / H) sqrt(A^2 + B^2)),
///   H0' = H0 / (1 - OG/d),  sigma' = (sigma - OG/d) / (1 - OG/d),
///   H = 1 + a1^2 + 9 a3^2 + 2 a1 (1 - 3 a3) cos 2psi - 6 a3 cos 4psi,
///   A = -2 a3 cos 5psi + a1 (1 - a3) cos 3psi + ((6 - 3 a1) a3^2 + (a1^2 - 3 a1) a3 + a1^2) cos psi,
///   B = -2 a3 sin 5psi + a1 (1 - a3) sin 3psi + ((6 + 3 a1) a3^2 + (3 a1 + a1^2) a3 + a1^2) sin psi,
/// with r_max the larger of lewisRadius at psi1 = 0 and psi2 = arccos(a1 (1 + a3) / (4 a3)) / 2
/// (psi2 only where |a1 (1 + a3) / (4 a3)| <= 1), and A, B, H taken at that psi.
/// Inputs: beam B, draft d, bilge radius R in [0, min(d, B/2)] [m], area coefficient sigma [-],
/// OG [m] < d (the axis above the keel, with sigma' > 0). Throws InputError("bilge_radius",
/// "OG", "sigma", "beam", "draft") outside these ranges, and lewisForm's errors.
RoundBilgeEddy ikedaRoundBilgeEddy(double beam, double draft, double sigma, double bilge_radius, double OG);

/// Ikeda's sharp-cornered barge [I93]: the equivalent linear damping
///   B_E = (2 / pi) rho d^4 w phi_a (H0^2 + 1 - OG/d) (H0^2 + (1 - OG/d)^2)
/// is that of B2E = rho d^4 C_R / 2 with
///   C_R = (3/2) (H0^2 + 1 - OG/d) (H0^2 + (1 - OG/d)^2)  [-].
/// It is the round-bilge form at R = 0 with C_P at its gamma -> inf limit 3/2 and r_max the
/// corner's distance from the roll axis, r^2 = d^2 (H0^2 + (1 - OG/d)^2) (tested). B, d the beam
/// between and the depth of the bilge corners [m]. Throws InputError("beam") for B < 0,
/// ("draft") for d <= 0, ("OG") for OG >= d (the axis at or below the corners).
double ikedaBargeEddy(double beam, double draft, double OG);

/// B2E = rho d^4 C_R / 2 [N m s^2/rad^2 per metre] (rho [kg/m^3], d [m]).
double eddyQuadraticDamping(double density, double draft, double C_R);

/// Kato's skin friction [K58] of a section rolling at amplitude phi_a [rad] and frequency w
/// [rad/s], with S_f the wetted girth [m] (per metre of length: the wetted area) and r_f the
/// mean distance of the wetted surface from the roll axis [m], kinematic viscosity nu [m^2/s]:
///   B_F = (4 / 3 pi) rho S_f r_f^3 w phi_a C_f,   C_f = 1.328 Re^-1/2 + 0.014 Re^-0.114,
///   Re = 0.512 (r_f phi_a)^2 w / nu.
/// In the time domain its laminar part is exactly linear in the roll rate,
///   B1F = (4 * 1.328 / (3 pi sqrt(0.512))) rho S_f r_f^2 sqrt(w nu)   [N m s/rad],
/// independent of phi_a; the turbulent part is made quadratic with its Re at phi_a,
///   B2F = (1/2) rho S_f r_f^3 0.014 Re^-0.114   [N m s^2/rad^2]
/// (its equivalent linear damping at phi_a is the formula's). Throws InputError for a
/// non-positive or non-finite argument ("density", "girth", "radius", "frequency",
/// "amplitude", "viscosity").
struct KatoFriction {
  double B1 = 0.0;           ///< laminar part [N m s/rad per metre]
  double B2 = 0.0;           ///< turbulent part [N m s^2/rad^2 per metre]
  double reynolds = 0.0;     ///< Re at phi_a [-]
  double Cf_laminar = 0.0;   ///< 1.328 Re^-1/2 [-]
  double Cf_turbulent = 0.0; ///< 0.014 Re^-0.114 [-]
};
KatoFriction katoFriction(double density, double viscosity, double girth, double radius, double frequency,
                          double amplitude);

}  // namespace nwt::bem::analytic
