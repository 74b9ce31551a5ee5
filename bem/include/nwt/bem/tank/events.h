// The events of a run that the tank survives instead of stopping: a breaking crest
// damped, water over a hull's deck edge or a run-up jet cut off, the cross-deck's
// underside touched by the surface. A driver collects them as they happen
// (Driver::takeEvents); the recorder writes them to events.csv and summary.json
// (docs/scenario.md, "Outputs").
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace nwt::bem {

/// What happened. The names (eventKindName) are the `kind` column of events.csv and
/// the keys of summary.json's `events.counts`.
enum class EventKind {
  Breaking = 0,        ///< a crest met the breaking criterion and is being damped
  Overtopping = 1,     ///< water above a hull's deck edge, spilled past it
  JetCut = 2,          ///< a thin run-up jet on a hull face (or a wall) cut off
  WetDeckContact = 3,  ///< the free surface at or above a beam's wet-deck underside
  WaterlineRepair = 4, ///< free-surface nodes next to a hull's contact found inside the hull and
                       ///< dropped, the contact moved to the surface's crossing; or a contact
                       ///< that arrived next to its deck edge put on it (jet_cut.h)
};
constexpr int kNumEventKinds = 5;

/// "breaking", "overtopping", "jet_cut", "wet_deck_contact", "waterline_repair".
const char* eventKindName(EventKind kind);

/// One event, tank frame W, SI. Fields that do not apply to a kind stay at their
/// defaults (-1 for indices, 0 for side, NaN for the values) and are written empty.
struct Event {
  EventKind kind = EventKind::Breaking;
  double t = NAN;         ///< time [s]
  double x = NAN;         ///< where along the tank [m]
  int body = -1;          ///< hull index (the tank's order), -1 when none
  int side = 0;           ///< the hull's face: -1 its left (x-) face, +1 its right (x+) face, 0 none
  int beam = -1;          ///< beam index (the scenario's order), -1 when none
  double energy = NAN;    ///< energy removed from the fluid [J/m]
  double volume = NAN;    ///< fluid area removed [m^2] (per metre of width: m^3/m)
  double runup = NAN;     ///< run-up height above the still water level [m]
  double velocity = NAN;  ///< relative (impact) velocity [m/s]
  double span = NAN;      ///< length wetted or affected [m]
};

/// Events in the order they happened.
using EventList = std::vector<Event>;

}  // namespace nwt::bem
