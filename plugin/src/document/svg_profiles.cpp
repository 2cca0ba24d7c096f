#include "document/svg_profiles.h"

#include <map>

#include "core/error.h"
#include "svg/svg_xml.h"

namespace dlls {
namespace {

void findById(xmlNode *node, std::map<std::string, xmlNode *> &wanted) {
    for (xmlNode *n = node; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        if (const auto it = wanted.find(xmlAttribute(n, "id")); it != wanted.end() && !it->second)
            it->second = n;
        if (n->children) findById(n->children, wanted);
    }
}

}  // namespace

std::string writeSvgProfiles(std::span<const uint8_t> svg,
                             const std::vector<ProfileOverride> &profiles) {
    XmlDocPtr doc = parseSvgXml(svg);
    std::map<std::string, xmlNode *> elements;
    for (const ProfileOverride &p : profiles) {
        if (p.id.empty()) throwInvalid("profile for an empty id");
        elements[p.id] = nullptr;
    }
    findById(xmlDocGetRootElement(doc.get()), elements);
    for (const ProfileOverride &p : profiles) {
        xmlNode *n = elements[p.id];
        if (!n) throwInvalid("profile for id \"" + p.id + "\": no such element");
        if (!xmlHasProp(n, reinterpret_cast<const xmlChar *>("data-height")))
            throwInvalid("profile for " + describeElement(n) + ": it has no data-height");
    }
    for (const ProfileOverride &p : profiles) {
        xmlNode *n = elements[p.id];
        const auto *name = reinterpret_cast<const xmlChar *>("data-profile");
        if (p.profile.flat()) {
            if (xmlAttr *a = xmlHasProp(n, name)) xmlRemoveProp(a);
        } else {
            xmlSetProp(n, name,
                       reinterpret_cast<const xmlChar *>(formatProfile(p.profile).c_str()));
        }
    }
    return serializeXml(doc.get());
}

}  // namespace dlls
