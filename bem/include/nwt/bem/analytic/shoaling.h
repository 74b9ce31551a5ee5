// Linear shoaling of a wave of fixed frequency over a gently varying depth, as code:
// the analytic reference of the bottom-profile validation (docs/validation.md). The
// separation of incident and reflected waves it uses is in reflection.h.
// Reference: Dean & Dalrymple (1991), "Water wave mechanics for engineers and
// scientists", sec. 4.6 (energy flux, Green's law).
#pragma once

#include "nwt/bem/analytic/reflection.h"

namespace nwt::bem::analytic {

/// Linear shoaling coefficient Ks = A(h) / A(h0) = sqrt(cg(h0) / cg(h)) [-]: the
/// energy flux E cg of a wave of frequency omega [rad/s] conserved between the depths
/// h0 and h [m] (no reflection, no refraction). Throws nwt::InputError on
/// non-positive arguments.
double shoalingCoefficient(double omega, double h0, double h, double gravity);

/// Green's law, the shallow-water limit of shoalingCoefficient: (h0 / h)^(1/4) [-].
double greenLaw(double h0, double h);

}  // namespace nwt::bem::analytic
