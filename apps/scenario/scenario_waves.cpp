// The wave sections of a scenario: wavemaker.* (its signal, spectrum and band),
// beach.*, absorber.* and waves.breaking. The values' rules are bem's (Wavemaker, WaveSpectrum,
// componentBand, Tank), run when parse builds the Tank or here through r.library.
#include <algorithm>

#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/csv_table.h"
#include "nwt/bem/wave_spectrum.h"
#include "nwt/bem/wavemaker.h"
#include "scenario_reader.h"

namespace nwt::app::detail {
namespace {

using bem::WaveSignal;

/// The spectrum: its type, height and period, or its table read beside the scenario.
void readSpectrumShape(const Reader& r, const YAML::Node& wm, Scenario& s, const std::string& origin) {
  auto& w = s.tank.wavemaker;
  auto& sp = w.spectrum;
  const bem::SpectrumOptions def;
  sp.type = r.choice(wm, "wavemaker.spectrum", kSpectra, def.type);
  const bool table = sp.type == bem::SpectrumType::Table;
  const Num hs = r.number(wm, "wavemaker.hs", def.hs);
  const Num tp = r.number(wm, "wavemaker.tp", table ? std::optional<double>(def.tp) : std::nullopt);
  const Num gamma = r.number(wm, "wavemaker.gamma", def.gamma);
  if (table) {
    r.check(!hs.given, hs, "not used with wavemaker.spectrum: file (the table sets the sea)");
    const std::string file = besideScenario(r.string(wm, "wavemaker.spectrum_file", std::nullopt), origin);
    r.library([&] { bem::readSpectrumCsv(file, sp); });
  } else {
    if (w.signal == WaveSignal::Irregular && !hs.given) r.missing("wavemaker.hs", wm, "a number in m", " for an irregular sea");
    const YAML::Node f = Reader::get(wm, "spectrum_file");
    if (f.IsDefined()) r.fail("wavemaker.spectrum_file", f, "wavemaker.spectrum_file needs wavemaker.spectrum: file");
  }
  r.check(!gamma.given || sp.type == bem::SpectrumType::Jonswap, gamma, "used with wavemaker.spectrum: jonswap only");
  sp.hs = hs.v, sp.tp = tp.v, sp.gamma = gamma.v;
}

/// The spectrum, band and seed or focus keys of an irregular or focused signal.
void readSpectrum(const Reader& r, const YAML::Node& wm, Scenario& s, const std::string& origin) {
  auto& w = s.tank.wavemaker;
  const bem::WavemakerOptions def;
  readSpectrumShape(r, wm, s, origin);
  w.components = int(r.integer(wm, "wavemaker.components", def.components).v);
  w.f_min = r.number(wm, "wavemaker.f_min", def.f_min).v;
  w.f_max = r.number(wm, "wavemaker.f_max", def.f_max).v;
  r.library([&] {  // the band with its defaults filled in (bem's rules)
    bem::SpectrumOptions shape = w.spectrum;
    if (w.signal == WaveSignal::Focused && !(shape.hs > 0)) shape.hs = 1.0;  // the shape only (the height is `crest`)
    const bem::WaveSpectrum spectrum(shape);
    const bem::ComponentBand band = bem::componentBand(w, spectrum);
    w.f_min = band.f_min, w.f_max = band.f_max;
    if (w.spectrum.tp == 0.0) w.spectrum.tp = 1.0 / spectrum.peakFrequency();
  });
  if (w.signal == WaveSignal::Irregular) {
    const Num seed = r.integer(wm, "wavemaker.seed", int(def.seed));
    r.check(seed.v >= 0, seed, "must be an integer >= 0");  // a YAML integer to std::uint64_t
    w.seed = static_cast<std::uint64_t>(seed.v);
    w.random_amplitudes = r.boolean(wm, "wavemaker.random_amplitudes", def.random_amplitudes);
  } else {
    w.focus_x = r.number(wm, "wavemaker.focus_x", std::nullopt).v;
    w.focus_t = r.number(wm, "wavemaker.focus_t", std::nullopt).v;
    w.crest = r.number(wm, "wavemaker.crest", std::nullopt).v;
  }
}

/// A required list of numbers in `unit` (bichromatic: frequencies, amplitudes); bem checks the values.
std::vector<double> numberList(const Reader& r, const YAML::Node& wm, const std::string& path, const char* unit) {
  const YAML::Node n = Reader::get(wm, leafOf(path));
  const std::string want = fmt::format("a list of numbers in {}", unit);
  if (!n.IsDefined()) r.missing(path, wm, want, " for a bichromatic sea");
  if (!n.IsSequence() || n.size() == 0) r.wrongType(path, n, want, wm);
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double x = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], x)) r.wrongType(path, n, want, wm);
    v.push_back(x);
  }
  return v;
}

/// A key of `wavemaker.` given for a signal that does not use it is an error, not ignored.
void rejectOtherSignalsKeys(const Reader& r, const YAML::Node& wm, WaveSignal signal) {
  const std::vector<std::pair<const char*, std::vector<WaveSignal>>> users = {
      {"amplitude", {WaveSignal::Regular}}, {"wave_height", {WaveSignal::Regular}},
      {"spectrum", {WaveSignal::Irregular, WaveSignal::Focused}}, {"hs", {WaveSignal::Irregular}},
      {"tp", {WaveSignal::Irregular, WaveSignal::Focused}}, {"gamma", {WaveSignal::Irregular, WaveSignal::Focused}},
      {"spectrum_file", {WaveSignal::Irregular, WaveSignal::Focused}},
      {"components", {WaveSignal::Irregular, WaveSignal::Focused}},
      {"f_min", {WaveSignal::Irregular, WaveSignal::Focused}}, {"f_max", {WaveSignal::Irregular, WaveSignal::Focused}},
      {"seed", {WaveSignal::Irregular}}, {"random_amplitudes", {WaveSignal::Irregular}},
      {"focus_x", {WaveSignal::Focused}}, {"focus_t", {WaveSignal::Focused}}, {"crest", {WaveSignal::Focused}},
      {"file", {WaveSignal::File}}, {"frequencies", {WaveSignal::Bichromatic}},
      {"amplitudes", {WaveSignal::Bichromatic}}};
  for (const auto& [key, sigs] : users) {
    const YAML::Node n = Reader::get(wm, key);
    if (!n.IsDefined() || std::find(sigs.begin(), sigs.end(), signal) != sigs.end()) continue;
    double v = 1.0;  // amplitude: 0 and wave_height: 0 say "no regular wave": allowed
    if (sigs.front() == WaveSignal::Regular && n.IsScalar() && YAML::convert<double>::decode(n, v) && v == 0.0) continue;
    std::vector<std::string> names;
    for (auto v : sigs) names.push_back(nameOf(kSignals, v));
    r.fail(std::string("wavemaker.") + key, n,
           fmt::format("wavemaker.{} is used with wavemaker.signal {} only, not {}", key, join(names, " or "),
                       nameOf(kSignals, signal)));
  }
}

/// The signal keys under `wavemaker.` (docs/scenario.md): each only with the signals
/// that use it; a table file read beside the scenario.
void readSignal(const Reader& r, const YAML::Node& wm, Scenario& s, const std::string& origin) {
  auto& w = s.tank.wavemaker;
  w.signal = r.choice(wm, "wavemaker.signal", kSignals, w.signal);
  rejectOtherSignalsKeys(r, wm, w.signal);
  if (w.signal == WaveSignal::File) {
    const std::string file = besideScenario(r.string(wm, "wavemaker.file", std::nullopt), origin);
    w.table = r.library([&] { return bem::readPaddleCsv(file); });
  }
  if (w.signal == WaveSignal::Irregular || w.signal == WaveSignal::Focused) readSpectrum(r, wm, s, origin);
  if (w.signal == WaveSignal::Bichromatic) {
    w.frequencies = numberList(r, wm, "wavemaker.frequencies", "Hz");
    w.amplitudes = numberList(r, wm, "wavemaker.amplitudes", "m");
  }
}

/// wavemaker.frequency: required where it is used (a regular wave, the beach's
/// damping); a spectral signal's default is its peak 1 / tp.
void readFrequency(const Reader& r, const YAML::Node& wm, bem::TankOptions& o) {
  auto& w = o.wavemaker;
  const Num freq = r.number(wm, "wavemaker.frequency", w.frequency);
  const bool spectral = w.signal == WaveSignal::Irregular || w.signal == WaveSignal::Focused;
  if (spectral && !freq.given) {
    w.frequency = 1.0 / w.spectrum.tp;  // the beach's damping scale: the spectrum's peak
    return;
  }
  const bool regularWave = bem::wavemakerMoves(w) && w.signal == WaveSignal::Regular;
  if ((regularWave || o.beach.enabled) && !freq.given)
    r.missing("wavemaker.frequency", wm, "a number in Hz",
              regularWave ? " when the wavemaker moves" : " when beach.enabled (damping ~ 2 pi f)");
  w.frequency = freq.v;
}

/// wavemaker.*: an idle wavemaker (type none) ignores its motion keys.
void readWavemaker(const Reader& r, const YAML::Node& wm, Scenario& s, const std::string& origin) {
  auto& w = s.tank.wavemaker;
  const bem::WavemakerOptions def;
  w.type = r.choice(wm, "wavemaker.type", kWavemakers, def.type);
  w.hinge_height = r.number(wm, "wavemaker.hinge_height", def.hinge_height).v;
  const Num amp = r.number(wm, "wavemaker.amplitude", def.amplitude);
  const Num height = r.number(wm, "wavemaker.wave_height", def.wave_height);
  w.ramp = r.number(wm, "wavemaker.ramp", def.ramp).v;
  w.stop = r.number(wm, "wavemaker.stop", def.stop, true).v;
  const Num order = r.integer(wm, "wavemaker.order", def.order);
  const bool active = w.type != bem::WavemakerType::None;
  w.amplitude = active ? amp.v : def.amplitude;
  w.wave_height = active ? height.v : def.wave_height;
  w.order = active ? int(order.v) : def.order;
  if (active) readSignal(r, wm, s, origin);
}

/// beach.*: the length is required with enabled: true.
void readBeach(const Reader& r, const YAML::Node& beach, bem::BeachOptions& b) {
  const bem::BeachOptions def;
  b.enabled = r.boolean(beach, "beach.enabled", def.enabled);
  const Num length = r.number(beach, "beach.length", def.length);
  if (b.enabled && !length.given) r.missing("beach.length", beach, "a number in m", " when beach.enabled");
  b.length = length.v;
  b.strength = r.number(beach, "beach.strength", def.strength).v;
  b.left_length = r.number(beach, "beach.left_length", def.left_length).v;
}

/// absorber.*: when the section is given, the zone starts a depth from the paddle and is
/// kZoneWavelengths wavelengths of wavemaker.frequency long unless its keys say otherwise.
void readAbsorber(const Reader& r, const YAML::Node& n, bem::TankOptions& o) {
  if (!n.IsDefined() || n.IsNull()) return;
  bem::AbsorberOptions& a = o.absorber;
  const bem::AbsorberOptions def;
  const double f = o.wavemaker.frequency;
  std::optional<double> length;
  if (f > 0.0 && o.tank.depth > 0.0)
    length = bem::kZoneWavelengths * 2.0 * M_PI / bem::analytic::waveNumber(2.0 * M_PI * f, o.tank.depth, o.fluid.gravity);
  a.start = r.number(n, "absorber.start", o.tank.depth).v;
  a.length = r.number(n, "absorber.length", length).v;
  a.strength = r.number(n, "absorber.strength", def.strength).v;
  a.on = r.number(n, "absorber.on", def.on).v;
}

/// wavemaker.absorption: by default, where bodies float in the waves of a paddle with a
/// linear target (flap or piston, a signal other than file), the paddle absorbs actively
/// (with the zone too, `both`, when an absorber section is given), so that a body placed in
/// a data file sees a clean steady state; otherwise `zone` (nothing, without a zone).
void readAbsorption(const Reader& r, const YAML::Node& wm, const YAML::Node& root, bem::TankOptions& o) {
  const auto& w = o.wavemaker;
  const YAML::Node bodies = Reader::get(root, "bodies");
  const bool hasBodies = bodies.IsSequence() && bodies.size() > 0;
  const bool target = w.type != bem::WavemakerType::None && w.signal != WaveSignal::File && bem::wavemakerMoves(w) &&
                      w.frequency > 0.0;
  const bem::Absorption def = !(hasBodies && target) ? bem::Absorption::Zone
                              : o.absorber.enabled() ? bem::Absorption::Both
                                                     : bem::Absorption::Active;
  o.wavemaker.absorption = r.choice(wm, "wavemaker.absorption", kAbsorptions, def);
}

/// waves.breaking: what a breaking crest in open water does (bem/breaking.h).
void readBreaking(const Reader& r, const YAML::Node& n, bem::BreakingOptions& b) {
  b.mode = r.choice(n, "waves.breaking", kBreaking, bem::BreakingOptions{}.mode);
}

}  // namespace

void readWaves(const Reader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node wm = Reader::get(root, "wavemaker");
  readWavemaker(r, wm, s, s.path);
  readBeach(r, Reader::get(root, "beach"), s.tank.beach);
  readFrequency(r, wm, s.tank);
  readAbsorber(r, Reader::get(root, "absorber"), s.tank);
  readAbsorption(r, wm, root, s.tank);
  readBreaking(r, Reader::get(root, "waves"), s.tank.breaking);
}

}  // namespace nwt::app::detail
