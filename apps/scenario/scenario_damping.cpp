// bodies.N.damping: the viscous damping of a free body (docs/scenario.md). The rules of the
// coefficients are those of bodies::addViscousDamping (>= 0, finite); `roll: ikeda` computes
// the roll terms from the section with bem::calcIkedaRollDamping, about the centre of mass,
// for the upright section at the still waterline of its given position.
#include <cmath>

#include "nwt/bem/hydrostatics.h"
#include "nwt/bem/roll_damping.h"
#include "scenario_reader.h"

namespace nwt::app::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kDof[3] = {"sway", "heave", "roll"};

/// damping.linear or .quadratic: [sway, heave, roll], each a number >= 0 in its own unit.
Eigen::Vector3d readTriple(const Reader& r, const YAML::Node& map, const std::string& path,
                           const char* const (&units)[3]) {
  const YAML::Node n = Reader::get(map, leafOf(path));
  if (!n.IsDefined() || n.IsNull()) return Eigen::Vector3d::Zero();
  const std::string want =
      fmt::format("a list of 3 numbers [sway {}, heave {}, roll {}]", units[0], units[1], units[2]);
  if (!n.IsSequence() || n.size() != 3) r.wrongType(path, n, want, map);
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const std::string at = fmt::format("{}.{}", path, i);
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v[i]) || !std::isfinite(v[i]))
      r.wrongType(at, n[i], fmt::format("a finite number in {} ({})", units[i], kDof[i]));
    if (v[i] < 0.0)
      r.fail(at, n[i], fmt::format("{} ({}) = {} {}: must be >= 0", at, kDof[i], n[i].Scalar(), units[i]));
  }
  return v;
}

/// The point B rolls about [m, in B]: a rig's axle (bodies.N.motion.axis), else the centre of mass.
Eigen::Vector2d rollAxis(const BodyOptions& b) { return b.motion.rig.axis_B.value_or(b.com_B); }

/// The lone hull's natural roll frequency without added inertia [rad/s]: sqrt(K44 / I_A), K44
/// the hydrostatic roll stiffness (at constant displacement: rho g A GM) of the upright hull at
/// its position, I_A its inertia about the roll axis (the centre of mass, or a rig's axle:
/// I_G + m |GA|^2).
double hydrostaticRollFrequency(const Reader& r, const YAML::Node& at, const std::string& path, const BodyOptions& b,
                                const bem::FluidOptions& fluid) {
  bem::BodyState upright;
  upright.p_WB = b.position;
  double k44 = 0.0;
  try {
    k44 = bem::calcHydrostaticStiffness(b.section, upright, b.com_B, fluid.density, fluid.gravity).roll;
  } catch (const InputError& e) {
    r.fail(path, at, fmt::format("{}: {}", path, e.what()));
  }
  if (!(k44 > 0.0))
    r.fail(path + ".frequency", at,
           fmt::format("{}: the upright hull has no positive roll stiffness (K44 = {:.6g} N m/rad), so Kato's "
                       "friction frequency has no default: give {}.frequency in Hz", path, k44, path));
  const double ga2 = (rollAxis(b) - b.com_B).squaredNorm();
  return std::sqrt(k44 / (b.inertia + b.mass * ga2));
}

}  // namespace

void readDamping(const Reader& r, const YAML::Node& item, const std::string& path, BodyOptions& b,
                 const bem::FluidOptions& fluid) {
  const std::string key = path + ".damping";
  const YAML::Node d = Reader::get(item, "damping");
  if (!d.IsDefined() || d.IsNull()) return;
  if (!d.IsMap()) r.wrongType(key, d, "a map (linear, quadratic, roll, ...)");
  r.checkKeys(d, key);
  auto& o = b.damping;
  o.linear = readTriple(r, d, key + ".linear", {"N s/m^2", "N s/m^2", "N m s/rad"});
  o.quadratic = readTriple(r, d, key + ".quadratic", {"N s^2/m^3", "N s^2/m^3", "N m s^2/rad^2"});
  static const std::vector<std::pair<std::string, bool>> kRoll = {{"none", false}, {"ikeda", true}};
  const bool ikeda = r.choice(d, key + ".roll", kRoll, false);
  for (const char* only : {"bilge_radius", "frequency", "amplitude", "viscosity"})
    if (!ikeda && Reader::get(d, only).IsDefined())
      r.fail(key + "." + only, Reader::get(d, only),
             fmt::format("{}.{}: is an input of `roll: ikeda` (roll is none)", key, only));
  if (b.motion.type != BodyMotionOptions::Type::Free)
    r.fail(key, d,
           fmt::format("{}: body `{}` is not free (motion.type); damping acts on a free body only", key, b.name));
  if (!ikeda) {
    if (!o.enabled())
      r.fail(key, d, fmt::format("{}: every coefficient is 0 and roll is none: the damping would do nothing "
                                 "(leave it out)", key));
    return;
  }
  bem::IkedaRollDampingOptions& io = o.ikeda_options;
  io.density = fluid.density;
  const Num radius = r.number(d, key + ".bilge_radius", 0.0);
  if (radius.given) io.bilge_radius = r.positive(radius);
  const Num f = r.number(d, key + ".frequency", 0.0);
  io.frequency = f.given ? 2.0 * kPi * r.positive(f) : hydrostaticRollFrequency(r, d, key, b, fluid);
  io.amplitude = r.positive(r.number(d, key + ".amplitude", io.amplitude));
  io.viscosity = r.positive(r.number(d, key + ".viscosity", io.viscosity));
  // Ikeda's terms about the roll axis (the centre of mass, or a rig's axle: OG its depth), of
  // the upright section at its position's waterline.
  try {
    o.ikeda = bem::calcIkedaRollDamping(b.section, 0.0 - b.position.y(), rollAxis(b), io);  // +0 at y = 0
  } catch (const InputError& e) {
    const std::string sub = e.key().substr(e.key().find('.') + 1);
    const YAML::Node at = Reader::get(d, sub).IsDefined() ? Reader::get(d, sub) : Reader::get(d, "roll");
    r.fail(key + ".roll", at, fmt::format("{}.roll: ikeda: {}", key, e.what()));
  }
}

}  // namespace nwt::app::detail
