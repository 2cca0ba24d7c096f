// svg_light_metadata.h: the light stored inside the SVG it lights.
//
//   <metadata id="dlls-light"><dlls:light
//   xmlns:dlls="urn:dlls:light:1">JSON</dlls:light></metadata>
//
// first in the root element. Reading finds the one element {urn:dlls:light:1}light anywhere
// (two are an error); writing removes the block it wrote before, inserts the new one after
// the root's start tag and leaves every other byte of the document as it was, then reads the
// result back to check it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "edit/light_document.h"

namespace dlls {

inline constexpr const char *kLightNamespace = "urn:dlls:light:1";

// Throws Error(Parse ...) for malformed SVG or metadata.
std::optional<StoredLight> readSvgLight(std::span<const uint8_t> svg);
// light == nullptr removes any stored light.
std::string writeSvgLight(std::span<const uint8_t> svg, const StoredLight *light);

}  // namespace dlls
