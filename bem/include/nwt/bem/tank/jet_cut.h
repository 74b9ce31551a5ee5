// The after-step treatment of the waterlines: each hull's two contacts with the free
// surface re-solved on the hull's exact outline, the free-surface nodes next to a
// contact kept outside the hull, thin run-up jets cut off, water let over a deck edge
// and its layer on the deck cut, each cut counted as an event with the volume it removed. It runs in the
// drivers' after-step hook (TankSimulation::step, and CoupledSimulation::step through
// HydroModel::remapFluidState / TankHydro), keeps every segment's node count (the
// coupled fluid state is a Simbody Z vector of fixed size) and, when it changed the
// surface, the driver restarts its integrator's history as after a regrid.
// Design, sources and limits: docs/architecture.md, "The waterline".
#pragma once

#include <vector>

#include "nwt/bem/geometry/body.h"
#include "nwt/bem/tank/events.h"

namespace nwt::bem {

class Tank;
struct FreeSurfaceState;

/// What treatWaterlines changed on one contact.
enum class ContactChange {
  None,         ///< nothing: the contact on the outline, no node inside, no jet, no water on the deck
  Projected,    ///< the contact node had drifted more than kContactDrift off the outline: put back on it
  Repaired,     ///< free-surface nodes next to the contact lay inside the hull: the contact moved to where
                ///< the surface crosses the outline, the nodes inside dropped and the count restored
  JetCut,       ///< a thin run-up jet cut off (EventKind::JetCut)
  Overtopping,  ///< water past the deck edge, or a layer on the deck cut (EventKind::Overtopping)
};

/// The drift [-] of a contact node off its hull's outline, in waterline spacings, beyond
/// which it is put back on it (a contact that passed a hull vertex, or a slow drift).
constexpr double kContactDrift = 0.02;

/// The treatment, after a step, at time t [s], of every hull's two contacts in `s`, the
/// bodies at `bodies` (their states at t). Per contact (body k's left contact is the last
/// node of segment k, its right contact the first node of segment k + 1), in k's frame B,
/// with h the waterline spacing (mesh.body_spacing, else mesh.free_surface_spacing):
///  1. the contact on the outline. When surface nodes next to it lie inside the outline,
///     the new contact is the crossing of the segment from the last node inside to the
///     next one outside (Phi interpolated along it), and the nodes from the contact to the
///     last one inside are dropped (EventKind::WaterlineRepair, with the area change).
///     Else a contact more than kContactDrift h off the outline goes back onto it (its
///     closest point), except one that climbed past its deck edge (HullOutline::deckEdge:
///     its closest point is the edge, and it is above the deck level): the water goes
///     over the edge, the contact onto the deck h/4 inboard of the edge, the old contact
///     kept as the next node (EventKind::Overtopping, no volume; with
///     hull.green_water = Stop a RunError "water over hull1's deck at t = ... s" instead).
///     A contact that the boundary has at its deck edge (within kVertexSnap h of it) but that
///     is not at it (isAtDeckEdge) and did not rise past it goes onto the edge exactly,
///     where it is held from the next step on (pinContactsAtDeckEdges). The area between
///     its foot (where the flow put it) and the edge, which the boundary's snap took into
///     the step's volume, is booked with its change (EventKind::WaterlineRepair when
///     nothing else changed the contact; else in the contact's event).
///  2. a jet: the nodes next to the contact within h of the outline with the hull on
///     their fluid side (a film between the surface and the face, or a layer on the deck);
///     where the film's thickness reaches h, interpolated between nodes, at a length L
///     along the surface from the contact with L sin(hull.jet_angle) > h (a wedge flatter
///     than jet_angle), the film is cut at the first node thicker than h, normal to the
///     face (the new contact is that node's closest point on the outline, with its Phi):
///     the jet cut-off of Zhao & Faltinsen (1993), as Tanizawa (1996) applies it at a
///     floating body (EventKind::JetCut; Overtopping when the film lay on the deck);
///  3. water on the deck that ran more than half the deck's width from its edge without a
///     cut: cut at its first node outboard of the edge, back to that node's closest point
///     of the outline (EventKind::Overtopping), so that it never reaches the far edge.
/// After a change that dropped or added nodes, the nodes from the new contact over the
/// next max(|d| + 4, 2 |d|) old nodes (d the count to restore) are spread evenly in chord
/// length along the cubic splines x(c), y(c), Phi(c) through them, so that the segment
/// keeps its node count; the nodes beyond keep their values bit for bit.
///
/// Each event (pushed onto `events`) has t, x of the new contact, body, side, volume: the
/// area cut off [m^2 per m] from the polygon of the surface's nodes, the cut and the
/// outline; energy: its potential energy rho g int y dA [J/m] (the kinetic part is not
/// known here); runup: the contact's height before [m]; span: the length cut along the
/// surface [m]. Returns the number of contacts changed (0: `s` is untouched). Depends
/// only on its arguments (restarts repeat it).
int treatWaterlines(const Tank& tank, double t, FreeSurfaceState& s, const std::vector<BodyState>& bodies,
                    EventList& events);

}  // namespace nwt::bem
