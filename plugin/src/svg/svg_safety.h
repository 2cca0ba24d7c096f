// svg_safety.h: the caps librsvg 2.54 lacks, applied to a parsed SVG before librsvg sees it,
// and the document made self-contained so librsvg never opens a file.
//
// librsvg has no memory or time budget, no attribute or nesting cap and no feTurbulence cap,
// recurses without bound through XInclude and <use> chains, and hands data: images to every
// gdk-pixbuf loader. Everything it would load is therefore checked here instead:
//   - counts: elements, attributes (per element and in all), character data, text to lay out;
//   - XInclude and CSS @import refused; url(...) and href only to "#fragments" in the
//     document, except <image> and <feImage>;
//   - <use>: no cycles, a bounded nesting depth once every reference is expanded (the stack
//     librsvg needs) and a bounded number of elements so expanded (its time);
//   - feTurbulence numOctaves <= 9;
//   - <image>/<feImage>: data: URLs (scheme and type in any case) of PNG or JPEG with their
//     header checked (size caps, one pixel budget for the document), or of SVG, which passes
//     this same check, recursively; files the document names are read here, confined to its
//     folder (io/confined_file.h), checked the same way and inlined as data: URLs.
// librsvg is then given no base file at all.
#pragma once

#include <libxml/tree.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "io/confined_file.h"

namespace dlls {

// Caps for untrusted SVG (docs/scenes.md, "Limits and confinement"); counts include nested SVG
// images.
inline constexpr size_t kMaxSvgBytes = 64u << 20;
inline constexpr size_t kMaxSvgElements = 200000;
inline constexpr size_t kMaxSvgAttributesPerElement = 1024;
inline constexpr size_t kMaxSvgAttributes = 1000000;
inline constexpr size_t kMaxSvgCharacterData = 8u << 20;   // bytes of text, CSS, metadata
inline constexpr size_t kMaxSvgTextCharacters = 65536;     // text laid out in <text>
inline constexpr int kMaxSvgRenderDepth = 128;             // nesting with <use> expanded
inline constexpr size_t kMaxSvgRenderedElements = 400000;  // elements with <use> expanded
inline constexpr int kMaxSvgImageNesting = 3;              // SVG images inside SVG images
inline constexpr int64_t kMaxEmbeddedImageSide = 16384;
inline constexpr int64_t kMaxEmbeddedPixels = int64_t(64) << 20;  // all images of a document
inline constexpr size_t kMaxEmbeddedBytes = 64u << 20;            // all images, encoded

// What one document and the images inside it have used of the caps.
struct SvgBudget {
    size_t elements = 0, attributes = 0, characterData = 0, textCharacters = 0;
    int64_t embeddedPixels = 0;
    size_t embeddedBytes = 0;
    int nesting = 0;                  // SVG images being checked around this one
    std::set<std::string> openFiles;  // files being checked around this one (cycles)
};

// A data: URL's payload: "data:[type][;params][;base64],payload" (scheme and type in any
// case), refused (Error Limit) beyond maxBytes decoded.
struct DataUrl {
    std::string mediaType;  // lower case, without parameters
    std::vector<uint8_t> bytes;
};
DataUrl decodeDataUrl(const std::string &url, size_t maxBytes, const std::string &what);

// The element's hrefs, trimmed: SVG 2's plain attribute and xlink:href (either may be used).
std::vector<std::string> hrefsOf(xmlNode *n);

// Checks `doc` against the caps and inlines the images it references (a <image> href is
// rewritten to a data: URL). files: where references resolve (empty baseDir: only data:
// URLs). Throws Error(Parse | Limit | Unsupported | Io) naming the element and line.
void secureSvgDocument(xmlDoc *doc, const Confinement &files, SvgBudget &budget);

}  // namespace dlls
