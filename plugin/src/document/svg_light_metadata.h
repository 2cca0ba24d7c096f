// svg_light_metadata.h: the light stored inside the SVG it lights.
//
//   <metadata id="dlls-light"><dlls:light
//   xmlns:dlls="urn:dlls:light:1">JSON</dlls:light></metadata>
//
// first in the root element (the JSON is either form of document/light_document.h). Reading finds
// the one element {urn:dlls:light:1}light anywhere (two are an error); writing removes the block it
// wrote before, inserts the new one after the root's start tag and leaves every other byte of the
// document as it was, then reads the result back to check it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "document/light_document.h"

namespace dlls {

inline constexpr const char *kLightNamespace = "urn:dlls:light:1";

// Throws Error(Parse ...) for malformed SVG or metadata. Either stored form reads as a set.
std::optional<StoredLightSet> readSvgLightSet(std::span<const uint8_t> svg);
// The stored light as one (Error(Unsupported) for a set dlls.document/1 cannot say).
std::optional<StoredLight> readSvgLight(std::span<const uint8_t> svg);
// light == nullptr removes any stored light. Writes the one-light form.
std::string writeSvgLight(std::span<const uint8_t> svg, const StoredLight *light);
// set == nullptr removes any stored light. Writes the set form, unless the document already
// stores exactly this set: then it is returned unchanged (in whichever form it has).
std::string writeSvgLightSet(std::span<const uint8_t> svg, const StoredLightSet *set);

}  // namespace dlls
