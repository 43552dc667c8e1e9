#include "core/print_path.hpp"

namespace mlslice {

const char* to_string(PathRole role) {
  switch (role) {
    case PathRole::ExternalPerimeter:
      return "External perimeter";
    case PathRole::Perimeter:
      return "Perimeter";
    case PathRole::OverhangPerimeter:
      return "Overhang perimeter";
    case PathRole::SolidInfill:
      return "Solid infill";
    case PathRole::TopSolidInfill:
      return "Top solid infill";
    case PathRole::InternalInfill:
      return "Internal infill";
    case PathRole::BridgeInfill:
      return "Bridge infill";
    case PathRole::Skirt:
      return "Skirt";
  }
  return "Unknown";
}

}  // namespace mlslice
