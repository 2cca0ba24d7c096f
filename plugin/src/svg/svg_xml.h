// svg_xml.h: parsing SVG bytes with libxml2 the one safe way (no network, no entities, no
// DTD loading, bounded size), shared by the scene loader and the stored-light metadata.
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace dlls {

struct XmlDocDeleter {
    void operator()(xmlDoc *doc) const { xmlFreeDoc(doc); }
};
using XmlDocPtr = std::unique_ptr<xmlDoc, XmlDocDeleter>;

// Throws Error(Parse or Limit) naming the problem; the root element is <svg>.
XmlDocPtr parseSvgXml(std::span<const uint8_t> svg);

// The document as bytes (throws Error(OutOfMemory)).
std::string serializeXml(xmlDoc *doc);

// Small helpers over libxml2's C API.
std::string xmlAttribute(xmlNode *node, const char *name);  // "" when absent
std::string xmlName(xmlNode *node);
// "<rect id="a"> (line 12)", for messages.
std::string describeElement(xmlNode *node);
std::string trimSpace(const std::string &s);
// Elements whose subtree is not rendered where it stands (defs, clipPath, style...).
bool isNonRenderingElement(const std::string &name);

// What a host adds to a document from a render (a light layer, its images and clip paths)
// carries this attribute, so that the document's next load skips it: a saved document is
// lit once, whoever renders it. (Before the marker, the Inkscape extension's layer was known
// by its id alone: that id counts too.)
inline constexpr const char *kOutputMarker = "data-dlls-output";
inline constexpr const char *kLegacyOutputLayerId = "dlls-light-layer";
// Unlinks and frees every element under root that is a host's render output; returns how many.
size_t removeRenderOutput(xmlNode *root);

}  // namespace dlls
