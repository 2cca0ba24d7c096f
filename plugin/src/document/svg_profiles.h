// svg_profiles.h: a document with raised elements' profiles written into their data-profile
// attributes (what an editor saves after a designer reshapes a top).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "scene/svg_objects.h"

namespace dlls {

// The SVG with each named element's data-profile set ("flat" removes it). Every element must
// exist and carry data-height (the profile's object); otherwise Error(InvalidArgument) naming
// it, and nothing is written. The document is parsed the one safe way (svg/svg_xml.h) and
// serialized again.
std::string writeSvgProfiles(std::span<const uint8_t> svg,
                             const std::vector<ProfileOverride> &profiles);

}  // namespace dlls
