#include "scene/svg_objects.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <set>

#include "core/error.h"
#include "scene/svg_xml.h"

namespace dlls {
namespace {

std::string attribute(xmlNode *node, const char *name) {
    xmlChar *value = xmlGetProp(node, reinterpret_cast<const xmlChar *>(name));
    if (!value) return {};
    std::string s(reinterpret_cast<const char *>(value));
    xmlFree(value);
    return s;
}
bool hasAttribute(xmlNode *node, const char *name) {
    return xmlHasProp(node, reinterpret_cast<const xmlChar *>(name)) != nullptr;
}
std::string name(xmlNode *node) {
    return reinterpret_cast<const char *>(node->name);
}

std::string trim(const std::string &s) {
    const size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool parseDouble(const std::string &text, double &out) {
    const std::string t = trim(text);
    const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
    return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(out);
}

std::string describe(xmlNode *node) {
    const std::string id = attribute(node, "id");
    return "<" + name(node) + (id.empty() ? "" : " id=\"" + id + "\"") + "> (line " +
           std::to_string(xmlGetLineNo(node)) + ")";
}

// A property from its presentation attribute or the inline style (style wins).
std::string property(xmlNode *node, const char *prop) {
    std::string value = attribute(node, prop);
    const std::string style = attribute(node, "style");
    size_t start = 0;
    while (start < style.size()) {
        const size_t end = std::min(style.find(';', start), style.size());
        const std::string decl = style.substr(start, end - start);
        const size_t colon = decl.find(':');
        if (colon != std::string::npos && trim(decl.substr(0, colon)) == prop)
            value = trim(decl.substr(colon + 1));
        start = end + 1;
    }
    return value;
}

double opacityProperty(xmlNode *node, const char *prop) {
    double v = 1;
    const std::string s = property(node, prop);
    if (s.empty()) return 1;
    if (!s.empty() && s.back() == '%') {
        if (!parseDouble(s.substr(0, s.size() - 1), v)) return 1;
        v /= 100;
    } else if (!parseDouble(s, v)) {
        return 1;
    }
    return std::clamp(v, 0.0, 1.0);
}

// Elements whose subtree is not rendered where it stands.
bool isNonRendering(const std::string &n) {
    static const std::set<std::string> names{
        "defs",           "clipPath", "mask",  "pattern",  "symbol", "marker", "linearGradient",
        "radialGradient", "filter",   "style", "metadata", "title",  "desc",   "script"};
    return names.count(n) > 0;
}

class Walker {
  public:
    Walker(const std::vector<HeightOverride> &overrides) {
        for (const auto &o : overrides) overrides_[o.id] = o;
    }

    void checkSafety(xmlNode *node) {
        for (xmlNode *n = node; n; n = n->next) {
            if (n->type != XML_ELEMENT_NODE) continue;
            if (++elements_ > kMaxSvgElements)
                throw Error(ErrorCode::Limit,
                            "SVG has more than " + std::to_string(kMaxSvgElements) + " elements");
            const std::string nm = name(n);
            if (nm == "include" && n->ns && n->ns->href &&
                std::strstr(reinterpret_cast<const char *>(n->ns->href), "XInclude"))
                throw Error(ErrorCode::Parse,
                            "SVG uses XInclude " + describe(n) + ", which is not accepted");
            if (nm == "feTurbulence") {
                double octaves = 1;
                const std::string s = attribute(n, "numOctaves");
                if (!s.empty() && (!parseDouble(s, octaves) || octaves > 9))
                    throw Error(ErrorCode::Limit,
                                "feTurbulence numOctaves above 9 is not accepted " + describe(n));
            }
            if (nm == "image") {
                std::string href = attribute(n, "href");
                if (href.empty()) {
                    xmlChar *x = xmlGetNsProp(
                        n, reinterpret_cast<const xmlChar *>("href"),
                        reinterpret_cast<const xmlChar *>("http://www.w3.org/1999/xlink"));
                    if (x) {
                        href = reinterpret_cast<const char *>(x);
                        xmlFree(x);
                    }
                }
                const std::string h = trim(href);
                if (h.rfind("data:", 0) == 0 && h.rfind("data:image/png", 0) != 0 &&
                    h.rfind("data:image/jpeg", 0) != 0)
                    throw Error(ErrorCode::Parse,
                                "embedded images must be PNG or JPEG " + describe(n));
            }
            if (n->children) checkSafety(n->children);
        }
    }

    void collectIds(xmlNode *node) {
        for (xmlNode *n = node; n; n = n->next) {
            if (n->type != XML_ELEMENT_NODE) continue;
            const std::string id = attribute(n, "id");
            if (!id.empty()) ids_.insert(id);
            if (n->children) collectIds(n->children);
        }
    }

    // Finds raised objects (outermost element with a height), document order.
    void findObjects(xmlNode *node, double inheritedOpacity) {
        for (xmlNode *n = node; n; n = n->next) {
            if (n->type != XML_ELEMENT_NODE) continue;
            const std::string nm = name(n);
            if (isNonRendering(nm)) continue;
            const double opacity = inheritedOpacity * opacityProperty(n, "opacity");
            const std::string id = attribute(n, "id");
            double height = 0, elevation = 0;
            bool raised = false;
            if (const auto it = overrides_.find(id); !id.empty() && it != overrides_.end()) {
                height = it->second.height;
                elevation = it->second.elevation;
                raised = height > 0;
                overridesUsed_.insert(id);
            } else if (hasAttribute(n, "data-height")) {
                if (!parseDouble(attribute(n, "data-height"), height) || height < 0)
                    throw Error(ErrorCode::Parse, "data-height of " + describe(n) +
                                                      " must be a number >= 0, got '" +
                                                      attribute(n, "data-height") + "'");
                if (hasAttribute(n, "data-elevation") &&
                    (!parseDouble(attribute(n, "data-elevation"), elevation) || elevation < 0))
                    throw Error(ErrorCode::Parse, "data-elevation of " + describe(n) +
                                                      " must be a number >= 0, got '" +
                                                      attribute(n, "data-elevation") + "'");
                raised = height > 0;
            }
            if (raised && nm != "svg") {
                SvgObject object;
                object.id = id;
                if (object.id.empty()) {
                    do object.id = "dlls-object-" + std::to_string(nextId_++);
                    while (ids_.count(object.id));
                    xmlSetProp(n, reinterpret_cast<const xmlChar *>("id"),
                               reinterpret_cast<const xmlChar *>(object.id.c_str()));
                    ids_.insert(object.id);
                }
                object.height = height;
                object.elevation = elevation;
                object.opacity = opacity * opacityProperty(n, "fill-opacity");
                objects.push_back(object);
                nodes.push_back(n);
                continue;  // a raised group is one object
            }
            if (n->children) findObjects(n->children, opacity);
        }
    }

    void checkOverridesUsed() const {
        for (const auto &[id, o] : overrides_)
            if (!overridesUsed_.count(id))
                throw Error(ErrorCode::InvalidArgument,
                            "height override for id \"" + id + "\": no such element");
    }

    std::vector<SvgObject> objects;
    std::vector<xmlNode *> nodes;

  private:
    std::map<std::string, HeightOverride> overrides_;
    std::set<std::string> overridesUsed_;
    std::set<std::string> ids_;
    size_t elements_ = 0;
    int nextId_ = 1;
};

// Forces full opacity on a node (inline style wins over attributes and earlier declarations).
void forceOpaque(xmlNode *n, bool subtree) {
    for (; n; n = subtree ? n->next : nullptr) {
        if (n->type == XML_ELEMENT_NODE) {
            const std::string style = attribute(n, "style");
            const std::string forced =
                style + (style.empty() ? "" : ";") + "opacity:1;fill-opacity:1;stroke-opacity:1";
            xmlSetProp(n, reinterpret_cast<const xmlChar *>("style"),
                       reinterpret_cast<const xmlChar *>(forced.c_str()));
            if (n->children) forceOpaque(n->children, true);
        }
        if (!subtree) break;
    }
}

std::string serialize(xmlDoc *doc) {
    xmlChar *buffer = nullptr;
    int size = 0;
    xmlDocDumpMemory(doc, &buffer, &size);
    if (!buffer) throw Error(ErrorCode::OutOfMemory, "cannot serialize the SVG");
    std::string s(reinterpret_cast<const char *>(buffer), static_cast<size_t>(size));
    xmlFree(buffer);
    return s;
}

}  // namespace

SvgDocuments prepareSvg(std::span<const uint8_t> svg,
                        const std::vector<HeightOverride> &overrides) {
    for (const auto &o : overrides) {
        if (o.id.empty()) throwInvalid("height override with an empty id");
        if (!std::isfinite(o.height) || o.height < 0)
            throwInvalid("height override for \"" + o.id + "\": height must be >= 0, got " +
                         formatNumber(o.height));
        if (!std::isfinite(o.elevation) || o.elevation < 0)
            throwInvalid("height override for \"" + o.id + "\": elevation must be >= 0, got " +
                         formatNumber(o.elevation));
    }

    XmlDocPtr doc = parseSvgXml(svg);
    xmlNode *root = xmlDocGetRootElement(doc.get());

    Walker walker(overrides);
    walker.checkSafety(root);
    walker.collectIds(root);
    walker.findObjects(root, 1.0);
    walker.checkOverridesUsed();

    SvgDocuments out;
    out.objects = walker.objects;
    out.preserveAspectRatio = trim(attribute(root, "preserveAspectRatio"));
    out.full = serialize(doc.get());
    for (xmlNode *n : walker.nodes) {
        forceOpaque(n, false);
        for (xmlNode *a = n->parent; a && a->type == XML_ELEMENT_NODE; a = a->parent) {
            const std::string style = attribute(a, "style");
            const std::string forced = style + (style.empty() ? "" : ";") + "opacity:1";
            xmlSetProp(a, reinterpret_cast<const xmlChar *>("style"),
                       reinterpret_cast<const xmlChar *>(forced.c_str()));
        }
    }
    out.shapes = serialize(doc.get());
    for (xmlNode *n : walker.nodes) {
        xmlUnlinkNode(n);
        xmlFreeNode(n);
    }
    out.flat = serialize(doc.get());
    return out;
}

}  // namespace dlls
