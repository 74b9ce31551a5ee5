// The names of the event kinds (events.h).
#include "nwt/bem/tank/events.h"

#include "nwt/bem/error.h"

namespace nwt::bem {

const char* eventKindName(EventKind kind) {
  switch (kind) {
    case EventKind::Breaking: return "breaking";
    case EventKind::Overtopping: return "overtopping";
    case EventKind::JetCut: return "jet_cut";
    case EventKind::WetDeckContact: return "wet_deck_contact";
    case EventKind::WaterlineRepair: return "waterline_repair";
  }
  NWT_ASSERT(false, "an EventKind without a name");
  return "";
}

}  // namespace nwt::bem
