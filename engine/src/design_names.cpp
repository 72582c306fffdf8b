// The names of the designer's enums (design.h) as the report, the progress callback, the CLI
// and the JS API spell them; constructionName and vFoldsName stay beside their parsers.
#include "popcard/design.h"

namespace popcard {

const char* changeKindName(DesignChange::Kind kind) {
  switch (kind) {
    case DesignChange::Kind::Dropped: return "dropped";
    case DesignChange::Kind::Flattened: return "flattened";
    case DesignChange::Kind::Leg: return "leg";
    case DesignChange::Kind::Beam: return "beam";
    case DesignChange::Kind::Fallback: return "fallback";
    case DesignChange::Kind::Hole: return "hole";
    case DesignChange::Kind::Strengthened: return "strengthened";
    case DesignChange::Kind::Sill: return "sill";
    case DesignChange::Kind::VStructure: return "vStructure";
  }
  return "unknown";
}

const char* designStageName(DesignStage stage) {
  switch (stage) {
    case DesignStage::Load: return "load";
    case DesignStage::Place: return "place";
    case DesignStage::Maps: return "maps";
    case DesignStage::Segment: return "segment";
    case DesignStage::Slice: return "slice";
    case DesignStage::Stabilise: return "stabilise";
    case DesignStage::Checks: return "checks";
    case DesignStage::Strength: return "strength";
    case DesignStage::Refit: return "refit";
    case DesignStage::Compare: return "compare";
    case DesignStage::Rescue: return "rescue";
    case DesignStage::VFolds: return "v-folds";
    case DesignStage::Done: return "done";
  }
  return "unknown";
}

}  // namespace popcard
