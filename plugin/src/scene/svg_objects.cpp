#include "scene/svg_objects.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <unordered_set>

#include "core/error.h"
#include "core/finite_number.h"
#include "image/color.h"
#include "light/light_params.h"
#include "svg/svg_safety.h"
#include "svg/svg_xml.h"

namespace dlls {
namespace {

bool hasAttribute(xmlNode *node, const char *name) {
    return xmlHasProp(node, reinterpret_cast<const xmlChar *>(name)) != nullptr;
}

bool parseDouble(const std::string &text, double &out) {
    return parseFiniteNumber(trimSpace(text), out);
}

// A property from its presentation attribute or the inline style (style wins).
std::string property(xmlNode *node, const char *prop) {
    std::string value = xmlAttribute(node, prop);
    const std::string style = xmlAttribute(node, "style");
    size_t start = 0;
    while (start < style.size()) {
        const size_t end = std::min(style.find(';', start), style.size());
        const std::string decl = style.substr(start, end - start);
        const size_t colon = decl.find(':');
        if (colon != std::string::npos && trimSpace(decl.substr(0, colon)) == prop)
            value = trimSpace(decl.substr(colon + 1));
        start = end + 1;
    }
    return value;
}

// A light list attribute: "none", or light names separated by spaces or commas (each at most
// 63 bytes, at most 16 of them); absent: every light.
LightList lightList(xmlNode *n, const char *attribute) {
    LightList list;
    if (!hasAttribute(n, attribute)) return list;
    list.allLights = false;
    const std::string text = xmlAttribute(n, attribute);
    std::string name;
    auto flush = [&] {
        if (name.empty()) return;
        if (name.size() > 63 || list.names.size() >= 16)
            throw Error(ErrorCode::Parse, std::string(attribute) + " of " + describeElement(n) +
                                              " names at most 16 lights of at most 63 bytes");
        list.names.push_back(name);
        name.clear();
    };
    for (char c : text) {
        if (c == ' ' || c == ',' || c == '\t' || c == '\n' || c == '\r')
            flush();
        else
            name += c;
    }
    flush();
    if (list.names.size() == 1 && list.names[0] == "none") list.names.clear();
    return list;
}

// "#rrggbb" or "#rgb" as linear RGB (the sRGB curve decoded); false for anything else.
bool parseHexColor(const std::string &text, std::array<double, 3> &out) {
    if (text.size() != 4 && text.size() != 7) return false;
    if (text[0] != '#') return false;
    auto digit = [](char c) {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    const bool shortForm = text.size() == 4;
    for (size_t c = 0; c < 3; ++c) {
        const int hi = digit(text[1 + c * (shortForm ? 1 : 2)]);
        const int lo = shortForm ? hi : digit(text[2 + c * 2]);
        if (hi < 0 || lo < 0) return false;
        out[c] = srgbToLinear(float(hi * 16 + lo) / 255.0f);
    }
    return true;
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

// An id librsvg can look up as "#id": an XML name of ASCII letters, digits, '_', '-', '.'.
bool isPlainId(const std::string &id) {
    if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])) || id[0] == '_'))
        return false;
    for (char c : id)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
            return false;
    return true;
}

// Whether any <style> element's text mentions `word`.
bool styleSheetsMention(xmlNode *n, const char *word) {
    for (; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        if (xmlName(n) == "style") {
            xmlChar *text = xmlNodeGetContent(n);
            const bool found = text && std::strstr(reinterpret_cast<const char *>(text), word);
            if (text) xmlFree(text);
            if (found) return true;
        }
        if (n->children && styleSheetsMention(n->children, word)) return true;
    }
    return false;
}

class Walker {
  public:
    Walker(const std::vector<HeightOverride> &overrides,
           const std::vector<ProfileOverride> &profiles) {
        for (const auto &o : overrides) overrides_[o.id] = o;
        for (const auto &p : profiles) profiles_[p.id] = p.profile;
    }

    void collectIds(xmlNode *node) {
        for (xmlNode *n = node; n; n = n->next) {
            if (n->type != XML_ELEMENT_NODE) continue;
            const std::string id = xmlAttribute(n, "id");
            if (!id.empty()) ids_.insert(id);
            if (n->children) collectIds(n->children);
        }
    }

    // Whether a filter applies at n: its filter attribute or style property (not "none").
    static bool hasFilter(xmlNode *n) {
        const std::string attribute = trimSpace(xmlAttribute(n, "filter"));
        if (!attribute.empty() && attribute != "none") return true;
        const std::string style = xmlAttribute(n, "style");
        for (size_t at = style.find("filter"); at != std::string::npos;
             at = style.find("filter", at + 1)) {
            const size_t colon = style.find_first_not_of(" \t\r\n", at + 6);
            if (colon == std::string::npos || style[colon] != ':') continue;
            const size_t value = style.find_first_not_of(" \t\r\n", colon + 1);
            if (value != std::string::npos && style.compare(value, 4, "none") != 0) return true;
        }
        return false;
    }
    static bool filterWithin(xmlNode *n) {
        if (hasFilter(n)) return true;
        for (xmlNode *c = n->children; c; c = c->next)
            if (c->type == XML_ELEMENT_NODE && filterWithin(c)) return true;
        return false;
    }
    // A style sheet that names filters may apply one to anything.
    bool styleSheetFilters = false;

    // Finds raised objects (outermost element with a height), document order.
    // filteredAbove: an ancestor of node has a filter.
    void findObjects(xmlNode *node, double inheritedOpacity, bool filteredAbove = false) {
        for (xmlNode *n = node; n; n = n->next) {
            if (n->type != XML_ELEMENT_NODE) continue;
            const std::string nm = xmlName(n);
            if (isNonRenderingElement(nm)) continue;
            const double opacity = inheritedOpacity * opacityProperty(n, "opacity");
            const std::string id = xmlAttribute(n, "id");
            double height = 0, elevation = 0;
            bool raised = false;
            HeightProfile profile;
            if (const auto it = overrides_.find(id); !id.empty() && it != overrides_.end()) {
                height = it->second.height;
                elevation = it->second.elevation;
                raised = height > 0;
                if (raised) profile = profileOf(n);
                overridesUsed_.insert(id);
            } else if (hasAttribute(n, "data-height")) {
                if (!parseDouble(xmlAttribute(n, "data-height"), height) || height < 0 ||
                    height > kMaxLength)
                    throw Error(ErrorCode::Parse, "data-height of " + describeElement(n) +
                                                      " must be a number in [0, 1e12], got '" +
                                                      xmlAttribute(n, "data-height") + "'");
                if (hasAttribute(n, "data-elevation") &&
                    (!parseDouble(xmlAttribute(n, "data-elevation"), elevation) || elevation < 0 ||
                     elevation > kMaxLength))
                    throw Error(ErrorCode::Parse, "data-elevation of " + describeElement(n) +
                                                      " must be a number in [0, 1e12], got '" +
                                                      xmlAttribute(n, "data-elevation") + "'");
                raised = height > 0;
                if (raised) profile = profileOf(n);
            }
            if (raised && nm != "svg") {
                SvgObject object;
                object.id = id;
                // (The object keeps reporting its own id.)
                object.layerId = layerIdFor(n, id);
                if (object.id.empty()) object.id = object.layerId;
                object.height = height;
                object.elevation = elevation;
                object.profile = profile;
                object.opacity = opacity * opacityProperty(n, "fill-opacity");
                if (hasAttribute(n, "data-transmittance")) {
                    const std::string text = xmlAttribute(n, "data-transmittance");
                    if (!parseHexColor(text, object.transmittance))
                        throw Error(ErrorCode::Parse,
                                    "data-transmittance of " + describeElement(n) +
                                        " must be a colour #rrggbb or #rgb, got '" + text + "'");
                    object.tinted = true;
                }
                object.filtered = styleSheetFilters || filteredAbove || filterWithin(n);
                object.casts = lightList(n, "data-casts");
                object.receives = lightList(n, "data-receives");
                if (objects.size() >= kMaxRaisedObjects)
                    throw Error(ErrorCode::Limit, "the SVG raises more than " +
                                                      std::to_string(kMaxRaisedObjects) +
                                                      " objects (" + describeElement(n) + ")");
                objects.push_back(object);
                nodes.push_back(n);
                continue;  // a raised group is one object
            }
            if (hasAttribute(n, "data-receives") && nm != "svg") {
                SvgRegion region;
                region.id = id;
                region.layerId = layerIdFor(n, id);
                if (region.id.empty()) region.id = region.layerId;
                region.receives = lightList(n, "data-receives");
                if (regions.size() >= kMaxReceiveRegions)
                    throw Error(ErrorCode::Limit, "the SVG has more than " +
                                                      std::to_string(kMaxReceiveRegions) +
                                                      " data-receives regions");
                regions.push_back(std::move(region));
            }
            if (n->children) findObjects(n->children, opacity, filteredAbove || hasFilter(n));
        }
    }

    // The element's data-profile (flat without one).
    HeightProfile profileOf(xmlNode *n) {
        HeightProfile profile;
        const std::string id = xmlAttribute(n, "id");
        if (const auto it = profiles_.find(id); !id.empty() && it != profiles_.end()) {
            profilesUsed_.insert(id);
            return it->second;
        }
        if (!hasAttribute(n, "data-profile")) return profile;
        const std::string text = xmlAttribute(n, "data-profile");
        std::string why;
        if (!parseProfile(text, profile, why))
            throw Error(ErrorCode::Parse, "data-profile of " + describeElement(n) + ": " + why +
                                              ", got '" + text + "'");
        return profile;
    }

    // The id librsvg draws an element by: its own, or one assigned when librsvg cannot look
    // that up (empty, or with spaces, quotes, '#'...).
    std::string layerIdFor(xmlNode *n, const std::string &id) {
        if (isPlainId(id)) return id;
        std::string layerId;
        do layerId = "dlls-object-" + std::to_string(nextId_++);
        while (ids_.count(layerId));
        xmlSetProp(n, reinterpret_cast<const xmlChar *>("id"),
                   reinterpret_cast<const xmlChar *>(layerId.c_str()));
        ids_.insert(layerId);
        return layerId;
    }

    void checkOverridesUsed() const {
        for (const auto &[id, o] : overrides_)
            if (!overridesUsed_.count(id))
                throw Error(ErrorCode::InvalidArgument,
                            "height override for id \"" + id + "\": no such element");
        for (const auto &[id, p] : profiles_)
            if (!profilesUsed_.count(id))
                throw Error(ErrorCode::InvalidArgument,
                            "profile override for id \"" + id + "\": no raised element has it");
    }

    std::vector<SvgObject> objects;
    std::vector<SvgRegion> regions;
    std::vector<xmlNode *> nodes;

  private:
    std::map<std::string, HeightOverride> overrides_;
    std::set<std::string> overridesUsed_;
    std::map<std::string, HeightProfile> profiles_;
    std::set<std::string> profilesUsed_;
    std::set<std::string> ids_;
    int nextId_ = 1;
};

// Forces full opacity on a node (inline style wins over attributes and earlier declarations).
void forceOpaque(xmlNode *n, bool subtree) {
    for (; n; n = subtree ? n->next : nullptr) {
        if (n->type == XML_ELEMENT_NODE) {
            const std::string style = xmlAttribute(n, "style");
            const std::string forced =
                style + (style.empty() ? "" : ";") + "opacity:1;fill-opacity:1;stroke-opacity:1";
            xmlSetProp(n, reinterpret_cast<const xmlChar *>("style"),
                       reinterpret_cast<const xmlChar *>(forced.c_str()));
            if (n->children) forceOpaque(n->children, true);
        }
        if (!subtree) break;
    }
}

}  // namespace

SvgDocuments prepareSvg(std::span<const uint8_t> svg, const std::vector<HeightOverride> &overrides,
                        const Confinement &files, const std::vector<ProfileOverride> &profiles) {
    for (const auto &p : profiles)
        if (p.id.empty()) throwInvalid("profile override with an empty id");
    for (const auto &o : overrides) {
        if (o.id.empty()) throwInvalid("height override with an empty id");
        if (!(o.height >= 0 && o.height <= kMaxLength))
            throwInvalid("height override for \"" + o.id + "\": height must be in [0, 1e12], got " +
                         formatNumber(o.height));
        if (!(o.elevation >= 0 && o.elevation <= kMaxLength))
            throwInvalid("height override for \"" + o.id +
                         "\": elevation must be in [0, 1e12], got " + formatNumber(o.elevation));
    }

    XmlDocPtr doc = parseSvgXml(svg);
    xmlNode *root = xmlDocGetRootElement(doc.get());
    removeRenderOutput(root);  // a saved render's light is not part of the scene

    SvgBudget budget;
    secureSvgDocument(doc.get(), files, budget);
    Walker walker(overrides, profiles);
    walker.collectIds(root);
    walker.styleSheetFilters = styleSheetsMention(root, "filter");
    walker.findObjects(root, 1.0);
    walker.checkOverridesUsed();

    SvgDocuments out;
    out.objects = walker.objects;
    out.regions = walker.regions;
    out.preserveAspectRatio = trimSpace(xmlAttribute(root, "preserveAspectRatio"));
    if (!out.regions.empty()) out.full = serializeXml(doc.get());
    const SvgBatchPlan batches = planObjectBatches(doc.get(), walker.nodes);
    out.objectBatches = batchObjects(doc.get(), walker.nodes, batches);
    // Each ancestor once: the objects of one group share it (a root with thousands of raised
    // children would otherwise collect thousands of copies of the same declaration).
    std::unordered_set<const xmlNode *> opaqueAncestors;
    struct OwnStyle {
        xmlNode *node;
        bool had;
        std::string style;
    };
    std::vector<OwnStyle> ownStyles;
    const auto *styleName = reinterpret_cast<const xmlChar *>("style");
    for (xmlNode *n : walker.nodes) {
        forceOpaque(n, false);
        for (xmlNode *a = n->parent; a && a->type == XML_ELEMENT_NODE; a = a->parent) {
            if (!opaqueAncestors.insert(a).second) break;  // it and its ancestors are done
            const std::string style = xmlAttribute(a, "style");
            ownStyles.push_back({a, xmlHasProp(a, styleName) != nullptr, style});
            const std::string forced = style + (style.empty() ? "" : ";") + "opacity:1";
            xmlSetProp(a, styleName, reinterpret_cast<const xmlChar *>(forced.c_str()));
        }
    }
    out.shapeBatches = batchObjects(doc.get(), walker.nodes, batches);
    // Only the shapes draw their ancestors opaque: the flat art keeps the groups' own opacity.
    for (const OwnStyle &own : ownStyles) {
        if (own.had)
            xmlSetProp(own.node, styleName, reinterpret_cast<const xmlChar *>(own.style.c_str()));
        else
            xmlUnsetProp(own.node, styleName);
    }
    for (xmlNode *n : walker.nodes) {
        xmlUnlinkNode(n);
        xmlFreeNode(n);
    }
    out.flat = serializeXml(doc.get());
    return out;
}

}  // namespace dlls
