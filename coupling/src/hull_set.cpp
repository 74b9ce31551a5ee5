#include "nwt/coupling/hull_set.h"

#include <fmt/format.h>

#include "nwt/bem/error.h"

namespace nwt::coupling {

HullSet& HullSet::add(const std::string& name, const SimTK::MobilizedBody& body, const bem::HullSection& section) {
  if (name.empty()) throw InputError("hulls", fmt::format("hull {}: the name is empty", hulls_.size()));
  if (!body.isInSubsystem())
    throw InputError("hulls", fmt::format("hull `{}`: its MobilizedBody is not in a matter subsystem", name));
  if (body.isGround()) throw InputError("hulls", fmt::format("hull `{}`: Ground cannot carry a hull", name));
  for (const Hull& h : hulls_) {
    if (h.name == name) throw InputError("hulls", fmt::format("hull `{}` is added twice (names are unique)", name));
    if (&h.body.getMatterSubsystem() == &body.getMatterSubsystem() &&
        h.body.getMobilizedBodyIndex() == body.getMobilizedBodyIndex())
      throw InputError("hulls", fmt::format("hull `{}`: its body already carries hull `{}`", name, h.name));
  }
  hulls_.push_back({name, body, section});
  return *this;
}

std::vector<bem::HullSection> HullSet::getSections() const {
  std::vector<bem::HullSection> out;
  for (const Hull& h : hulls_) out.push_back(h.section);
  return out;
}

std::vector<SimTK::MobilizedBody> HullSet::getBodies() const {
  std::vector<SimTK::MobilizedBody> out;
  for (const Hull& h : hulls_) out.push_back(h.body);
  return out;
}

std::vector<std::string> HullSet::getNames() const {
  std::vector<std::string> out;
  for (const Hull& h : hulls_) out.push_back(h.name);
  return out;
}

std::vector<bem::BodyState> HullSet::calcPoses(const SimTK::State& state) const {
  std::vector<bem::BodyState> out;
  if (hulls_.empty()) return out;
  const SimTK::System& system = hulls_[0].body.getMatterSubsystem().getSystem();
  if (state.getSystemStage() < SimTK::Stage::Velocity) system.realize(state, SimTK::Stage::Velocity);
  for (const Hull& h : hulls_) {
    bem::BodyState b = calcBodyPose(state, h.body);
    const SimTK::SpatialVec V = h.body.getBodyVelocity(state);  // [omega; v of B's origin] in W
    b.v_WB = {V[1][0], V[1][1]};
    b.omega = V[0][2];
    out.push_back(b);
  }
  return out;
}

std::vector<StaticsHull> HullSet::calcStaticsHulls(const SimTK::State& state) const {
  const std::vector<bem::BodyState> poses = calcPoses(state);
  std::vector<StaticsHull> out;
  for (size_t k = 0; k < hulls_.size(); ++k) out.push_back({hulls_[k].body, hulls_[k].section, hulls_[k].name, poses[k]});
  return out;
}

}  // namespace nwt::coupling
