#include "nwt/scenario/damping.h"

#include <fmt/format.h>

#include <algorithm>

namespace nwt::app {
namespace {

nlohmann::json triple(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

nlohmann::json ikedaJson(const bem::IkedaRollDamping& k, const bem::IkedaRollDampingOptions& o) {
  const bem::RollDampingSection& s = k.section;
  nlohmann::json j = {
      {"method", k.eddy_method},
      {"C_R", k.C_R},
      {"eddy_B2_N_m_s2_per_rad2", k.eddy_B2},
      {"friction",
       {{"B1_N_m_s_per_rad", k.friction.B1},
        {"B2_N_m_s2_per_rad2", k.friction.B2},
        {"reynolds", k.friction.reynolds},
        {"Cf_laminar", k.friction.Cf_laminar},
        {"Cf_turbulent", k.friction.Cf_turbulent}}},
      {"B1_N_m_s_per_rad", k.B1()},
      {"B2_N_m_s2_per_rad2", k.B2()},
      {"section",
       {{"waterline_y_m", s.level},
        {"beam_m", s.beam},
        {"draft_m", s.draft},
        {"area_m2", s.area},
        {"sigma", s.sigma},
        {"H0", s.beam / (2.0 * s.draft)},
        {"OG_m", s.OG},
        {"girth_m", s.girth},
        {"mean_radius_m", s.mean_radius},
        {"corner_beam_m", s.corner_beam},
        {"corner_depth_m", s.corner_depth}}},
      {"options",
       {{"frequency_rad_s", o.frequency},
        {"amplitude_rad", o.amplitude},
        {"viscosity_m2_s", o.viscosity},
        {"bilge_radius_m", o.bilge_radius ? nlohmann::json(*o.bilge_radius) : nlohmann::json(nullptr)}}}};
  if (k.round_bilge) {
    const auto& r = *k.round_bilge;
    j["round_bilge"] = {{"a1", r.lewis.a1}, {"a3", r.lewis.a3}, {"r_max_m", r.r_max}, {"gamma", r.gamma},
                        {"C_P", r.C_P},     {"f1", r.f1},       {"f2", r.f2},         {"f3", r.f3}};
  }
  return j;
}

}  // namespace

bool hasDamping(const Scenario& sc) {
  return std::any_of(sc.bodies.begin(), sc.bodies.end(), [](const BodyOptions& b) { return b.damping.enabled(); });
}

nlohmann::json dampingJson(const Scenario& sc) {
  nlohmann::json j = nlohmann::json::object();
  for (const BodyOptions& b : sc.bodies) {
    const BodyOptions::Damping& d = b.damping;
    if (!d.enabled()) continue;
    nlohmann::json e = {{"units", {{"linear", "N s/m^2, N s/m^2, N m s/rad"},
                                   {"quadratic", "N s^2/m^3, N s^2/m^3, N m s^2/rad^2"}}},
                        {"linear", triple(d.totalLinear())},
                        {"quadratic", triple(d.totalQuadratic())},
                        {"given", {{"linear", triple(d.linear)}, {"quadratic", triple(d.quadratic)}}},
                        {"ikeda", nullptr}};
    if (d.ikeda) e["ikeda"] = ikedaJson(*d.ikeda, d.ikeda_options);
    j[b.name] = e;
  }
  return j;
}

std::string dampingReport(const Scenario& sc) {
  std::string r;
  for (const BodyOptions& b : sc.bodies) {
    const BodyOptions::Damping& d = b.damping;
    if (!d.enabled()) continue;
    const Eigen::Vector3d l = d.totalLinear(), q = d.totalQuadratic();
    r += fmt::format("  damping    {:<8} linear [{:.4g} N s/m^2, {:.4g} N s/m^2, {:.4g} N m s/rad], quadratic "
                     "[{:.4g} N s^2/m^3, {:.4g} N s^2/m^3, {:.4g} N m s^2/rad^2]\n",
                     b.name, l(0), l(1), l(2), q(0), q(1), q(2));
    if (!d.ikeda) continue;
    const bem::IkedaRollDamping& k = *d.ikeda;
    const bem::RollDampingSection& s = k.section;
    r += fmt::format("  damping    {:<8} ikeda ({}): C_R {:.4g}, eddy B2 {:.4g} N m s^2/rad^2 (d {:.4g} m, H0 {:.4g}, "
                     "OG {:.4g} m); Kato friction B1 {:.4g} N m s/rad at {:.4g} rad/s, B2 {:.3g} (Re {:.3g})\n",
                     b.name, k.eddy_method, k.C_R, k.eddy_B2,
                     k.eddy_method == "barge" ? s.corner_depth : s.draft,
                     k.eddy_method == "barge" ? s.corner_beam / (2.0 * s.corner_depth) : s.beam / (2.0 * s.draft),
                     s.OG, k.friction.B1, d.ikeda_options.frequency, k.friction.B2, k.friction.reynolds);
  }
  return r;
}

}  // namespace nwt::app
