// Tank: the option checks (the constructor) and the bottom profile's corners.
#include "nwt/bem/tank/tank.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/solver/bem_solver.h"
#include "nwt/bem/tank/waterline.h"

namespace nwt::bem {

namespace {

void requirePositive(double v, const char* key, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(key, detail::cat(key, " = ", v, " ", unit, ": must be > 0"));
}

/// `v` [unit] must satisfy `ok`; else InputError "key = v unit: <what>".
template <class V>
void require(bool ok, const std::string& key, V v, const char* unit, const std::string& what) {
  if (!ok) throw InputError(key, detail::cat(key, " = ", v, *unit ? " " : "", unit, ": ", what));
}

/// A spacing [m] must lie in (0, max] (`of` names max) and give at most
/// MeshOptions::kMaxNodesPerLine nodes along `length` [m] (`along` names it; else the
/// node count overflows an int and the matrix any memory).
void requireSpacing(double spacing, const char* key, double max, const char* of, double length, const char* along) {
  require(spacing > 0.0 && spacing <= max, key, spacing, "m", detail::cat("must be in (0, ", of, " = ", max, " m]"));
  const double most = MeshOptions::kMaxNodesPerLine;
  require(length / spacing <= most, key, spacing, "m",
          detail::cat("must be >= ", along, " = ", length, " m / ", most, " (it gives ", length / spacing,
                      " nodes along it)"));
}

/// fluid.*, tank.length, tank.depth, time.dt, solver.*, initial.*: the rules of single
/// sections, checked before anything is built from them.
const TankOptions& checkSections(const TankOptions& o) {
  requirePositive(o.tank.length, "tank.length", "m");
  requirePositive(o.tank.depth, "tank.depth", "m");
  requirePositive(o.fluid.density, "fluid.density", "kg/m^3");
  requirePositive(o.fluid.gravity, "fluid.gravity", "m/s^2");
  const double L = o.tank.length, h = o.tank.depth;
  // time.dt against time.end is the run's rule (checkRunSettings): the model needs a step.
  requirePositive(o.time.dt, "time.dt", "s");
  require(o.time.corrector_reuse >= 0.0 && o.time.corrector_reuse <= 1e-3, "time.corrector_reuse",
          o.time.corrector_reuse, "", "must be in [0, 1e-3] (a fraction of an element's chord)");
  checkSolverOptions(o.solver);
  const auto& ini = o.initial;
  if (ini.type == InitialSurface::SolitaryWave)
    require(ini.amplitude > 0.0 && ini.amplitude < h, "initial.amplitude", ini.amplitude, "m",
            detail::cat("must be in (0, tank.depth = ", h, " m)"));
  else
    require(ini.amplitude >= 0.0 && ini.amplitude < h, "initial.amplitude", ini.amplitude, "m",
            detail::cat("must be in [0, tank.depth = ", h, " m)"));
  require(ini.mode >= 1, "initial.mode", ini.mode, "", "must be >= 1");
  require(ini.x0 >= 0.0 && ini.x0 <= L, "initial.x0", ini.x0, "m", detail::cat("must be in [0, tank.length = ", L, " m]"));
  return o;
}

/// mesh.*; `farDepth` [m]: the depth of the far wall.
void checkMesh(const MeshOptions& m, const TankGeometryOptions& t, double farDepth) {
  const double L = t.length, fs = m.free_surface_spacing;
  requireSpacing(fs, "mesh.free_surface_spacing", L, "tank.length", L, "tank.length");
  requireSpacing(m.wall_spacing, "mesh.wall_spacing", t.depth, "tank.depth", std::max(t.depth, farDepth),
                 farDepth > t.depth ? "the far wall's depth" : "tank.depth");
  requireSpacing(m.bottom_spacing, "mesh.bottom_spacing", L, "tank.length", L, "tank.length");
  require(m.smoothing_every >= 0, "mesh.smoothing_every", m.smoothing_every, "steps", "must be >= 0 (0 = off)");
  require(m.smoothing_points >= 5 && m.smoothing_points <= 13 && m.smoothing_points % 2 == 1, "mesh.smoothing_points",
          m.smoothing_points, "nodes", "must be 5, 7, 9, 11 or 13");
  require(m.smoothing_taper >= 0, "mesh.smoothing_taper", m.smoothing_taper, "nodes", "must be >= 0 (0 = none)");
  require(m.smoothing_contact_nodes >= 0, "mesh.smoothing_contact_nodes", m.smoothing_contact_nodes, "nodes",
          "must be >= 0 (0 = none)");
  require(m.regrid_every >= 0, "mesh.regrid_every", m.regrid_every, "steps", "must be >= 0 (0 = off)");
  require(m.regrid_ratio == 0.0 || (m.regrid_ratio > 1.0 && std::isfinite(m.regrid_ratio)), "mesh.regrid_ratio",
          m.regrid_ratio, "", "must be 0 (regrid at every check) or > 1");
  require(m.body_spacing == 0.0 || (m.body_spacing >= fs / 100.0 && m.body_spacing <= fs), "mesh.body_spacing",
          m.body_spacing, "m",
          detail::cat("must be 0 (off) or in [mesh.free_surface_spacing / 100, mesh.free_surface_spacing] = [",
                      fs / 100.0, ", ", fs, "] m"));
  require(m.body_transition > 0.0 && std::isfinite(m.body_transition), "mesh.body_transition", m.body_transition, "m",
          "must be > 0 and finite");
}

/// beach.*: the damping zone at the far wall, and the one at x = 0 (wavemaker type
/// none); their damping scales with wavemaker.frequency (after the Wavemaker's checks,
/// which name a moving wavemaker's frequency first).
void checkBeach(const TankOptions& o) {
  const auto& b = o.beach;
  const double L = o.tank.length, f = o.wavemaker.frequency;
  require(f >= 0.0 && std::isfinite(f), "wavemaker.frequency", f, "Hz", "must be >= 0 and finite");
  if (b.enabled) require(f > 0.0, "wavemaker.frequency", f, "Hz", "must be > 0 when beach.enabled (damping ~ 2 pi f)");
  require(b.left_length >= 0.0 && b.left_length < L, "beach.left_length", b.left_length, "m",
          detail::cat("must be in [0, tank.length = ", L, " m)"));
  if (b.left_length > 0.0) {
    require(o.wavemaker.type == WavemakerType::None, "beach.left_length", b.left_length, "m",
            "a left beach needs wavemaker.type none (it would absorb the generated waves)");
    require(b.enabled, "beach.left_length", b.left_length, "m", "needs beach.enabled: true");
  }
  if (!b.enabled) return;
  require(b.length > 0.0 && b.length < L, "beach.length", b.length, "m",
          detail::cat("must be in (0, tank.length = ", L, " m)"));
  requirePositive(b.strength, "beach.strength", "(-)");
  require(b.left_length + b.length < L, "beach.left_length", b.left_length, "m",
          detail::cat("the two zones must fit in the tank: beach.left_length + beach.length = ", b.left_length + b.length,
                      " m must be < tank.length = ", L, " m"));
}

/// bodies.<k>.nodes_per_segment, node_grading and jet_angle of every hull.
void checkHulls(const std::vector<HullSection>& hulls) {
  for (size_t k = 0; k < hulls.size(); ++k) {
    const std::string key = detail::cat("bodies.", k);
    const double most = MeshOptions::kMaxNodesPerLine, q = hulls[k].node_grading;
    require(hulls[k].nodes_per_segment >= 4 && hulls[k].nodes_per_segment <= most, key + ".nodes_per_segment",
            hulls[k].nodes_per_segment, "", detail::cat("must be in [4, ", most, "]"));
    require(q >= 1.0 && q <= HullSection::kMaxNodeGrading, key + ".node_grading", q, "",
            detail::cat("must be in [1, ", HullSection::kMaxNodeGrading, "] (1 = uniform spacing)"));
    require(hulls[k].shape != HullSection::Shape::Circle || q == 1.0, key + ".node_grading", q, "",
            "a circle's nodes are uniform: polygon hulls only");
    const double a = hulls[k].jet_angle;
    require(a > 0.0 && a <= 0.25 * M_PI, key + ".jet_angle", a, "rad", "must be in (0, pi/4] (jet_cut.h)");
  }
}

std::string pointText(const BottomPoint& b) { return detail::cat("[", b.x, ", ", b.depth, "] m"); }

/// The bottom rules that involve the wavemaker and the initial surface (see
/// TankGeometryOptions::bottom); `c` = bottomCorners(o.tank).
void checkBottomUse(const TankOptions& o, const std::vector<Eigen::Vector2d>& c) {
  const auto& B = o.tank.bottom;
  const double h = o.tank.depth;
  const auto& w = o.wavemaker;
  if (w.type == WavemakerType::Piston && o.tank.bottom.size() > 0) {
    if (c[1].y() != c[0].y())
      throw InputError("tank.bottom.1", detail::cat("tank.bottom.1 = ", pointText(B[1]),
                                                    ": with a piston the first piece must be level (depth = tank.depth = ",
                                                    h, " m): the piston's foot slides along it"));
    if (!(c[1].x() > w.amplitude + o.mesh.bottom_spacing))
      throw InputError("tank.bottom", detail::cat("tank.bottom: the first kink (x = ", c[1].x(),
                                                  " m) must lie beyond the piston's reach, wavemaker.amplitude + "
                                                  "mesh.bottom_spacing = ", w.amplitude + o.mesh.bottom_spacing, " m"));
  }
  if (o.initial.type != InitialSurface::Still && c.size() > 2)
    throw InputError("tank.bottom", "tank.bottom: initial.type standing_wave and solitary_wave assume a flat bottom; "
                                    "give a flat profile (all depths equal) or initial.type: still");
}

}  // namespace

std::vector<Eigen::Vector2d> bottomCorners(const TankGeometryOptions& tank) {
  const double L = tank.length, h = tank.depth;
  const auto& B = tank.bottom;
  if (B.empty()) return {{0.0, -h}, {L, -h}};
  if (B.size() < 2)
    throw InputError("tank.bottom", detail::cat("tank.bottom has ", B.size(),
                                                " point: it needs at least 2, [[0, d0], ..., [tank.length, dn]] in m"));
  for (size_t i = 0; i < B.size(); ++i) {
    const std::string key = detail::cat("tank.bottom.", i);
    const std::string is = detail::cat(key, " = ", pointText(B[i]), ": ");
    if (!(B[i].depth > 0.0) || !std::isfinite(B[i].depth))
      throw InputError(key, is + "the depth must be > 0 and finite (the bottom lies below the still water, y = 0)");
    if (!std::isfinite(B[i].x)) throw InputError(key, is + "x must be finite");
    if (i == 0 && B[i].x != 0.0) throw InputError(key, is + "the first point must be at x = 0 m (the wavemaker)");
    if (i > 0 && !(B[i].x > B[i - 1].x))
      throw InputError(key, is + detail::cat("x must be > the previous point's x = ", B[i - 1].x, " m (increasing)"));
  }
  if (std::abs(B.back().x - L) > 1e-9 * L)
    throw InputError(detail::cat("tank.bottom.", B.size() - 1),
                     detail::cat("tank.bottom.", B.size() - 1, " = ", pointText(B.back()),
                                 ": the last point must be at x = tank.length = ", L, " m"));
  if (B.front().depth != h)
    throw InputError("tank.depth", detail::cat("tank.depth = ", h, " m: must equal the depth of tank.bottom.0 = ",
                                               B.front().depth, " m (the depth at the wavemaker)"));
  std::vector<Eigen::Vector2d> c{{0.0, -B.front().depth}};
  for (size_t i = 1; i < B.size(); ++i) {
    const Eigen::Vector2d p(i + 1 == B.size() ? L : B[i].x, -B[i].depth);
    if (c.size() >= 2) {  // drop the previous corner when it is no kink
      const Eigen::Vector2d a = c[c.size() - 2], m = c.back();
      if (!isKink(m - a, p - m)) c.pop_back();
    }
    c.push_back(p);
  }
  return c;
}

Tank::Tank(const TankOptions& o, std::vector<HullSection> hulls)
    : o_(checkSections(o)), hulls_(std::move(hulls)), wm_(o.wavemaker, o.tank.depth, o.fluid.gravity), absorber_(o, wm_),
      active_(o, wm_), incident_(o, wm_) {
  o_.wavemaker = wm_.options();  // the amplitude derived from wave_height
  checkHulls(hulls_);
  bed_ = nwt::bem::bottomCorners(o.tank);
  checkMesh(o.mesh, o.tank, -bed_.back().y());
  checkBottomUse(o_, bed_);
  checkBeach(o);
  const auto& w = o_.wavemaker;
  if (w.type != WavemakerType::None && w.signal == WaveSignal::Focused)
    require(w.focus_x >= 0.0 && w.focus_x <= o.tank.length, "wavemaker.focus_x", w.focus_x, "m",
            detail::cat("must be in [0, tank.length = ", o.tank.length, " m]"));
  // A gauge reads the free-surface spline; where the water is shallower than the
  // elements (the larger of the free-surface and bottom spacing), the free surface
  // and the bottom are closer than one element and the BEM's near-singular
  // integrals between them are not resolved: such a gauge is refused.
  const double minDepth = std::max(o.mesh.free_surface_spacing, o.mesh.bottom_spacing);
  for (size_t i = 0; i < o.gauges.size(); ++i) {
    const double x = o.gauges[i].x;
    const std::string key = detail::cat("gauges.", i, ".x");
    require(x >= 0.0 && x <= o.tank.length, key, x, "m", detail::cat("must be in [0, tank.length = ", o.tank.length, " m]"));
    if (o.gauges[i].incident && incident_.empty())
      throw InputError(detail::cat("gauges.", i, ".incident"),
                       detail::cat("gauges.", i, ".incident = true: an incident gauge records the paddle's linear wave, ",
                                   "and this wavemaker has none (type none, or signal file)"));
    require(calcDepth(x) >= minDepth, key, x, "m",
            detail::cat("the depth there, ", calcDepth(x), " m, is below the mesh's element length max(mesh.free_surface_spacing, "
                        "mesh.bottom_spacing) = ", minDepth, " m: the mesh cannot resolve it"));
  }
  const BreakingOptions& br = o.breaking;  // breaking.h (C++ only besides waves.breaking)
  require(br.threshold > 0.0 && br.threshold <= 2.0, "breaking.threshold", br.threshold, "", "must be in (0, 2]");
  require(br.alpha >= 0.0 && std::isfinite(br.alpha), "breaking.alpha", br.alpha, "", "must be >= 0 and finite");
  for (size_t i = 0; i + 1 < bed_.size(); ++i) {
    const double dx = bed_[i + 1].x() - bed_[i].x(), d0 = -bed_[i].y(), d1 = -bed_[i + 1].y();
    stillVolume_ += dx * (d0 + d1) / 2.0;
    stillPotential_ -= o.fluid.density * o.fluid.gravity * dx * (d0 * d0 + d0 * d1 + d1 * d1) / 6.0;
  }
}

}  // namespace nwt::bem
