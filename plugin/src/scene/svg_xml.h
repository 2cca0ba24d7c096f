// svg_xml.h: parsing SVG bytes with libxml2 the one safe way (no network, no entities, no
// DTD loading, bounded size), shared by the scene loader and the stored-light metadata.
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <cstdint>
#include <memory>
#include <span>

namespace dlls {

struct XmlDocDeleter {
    void operator()(xmlDoc *doc) const { xmlFreeDoc(doc); }
};
using XmlDocPtr = std::unique_ptr<xmlDoc, XmlDocDeleter>;

// Throws Error(Parse or Limit) naming the problem; the root element is <svg>.
XmlDocPtr parseSvgXml(std::span<const uint8_t> svg);

}  // namespace dlls
