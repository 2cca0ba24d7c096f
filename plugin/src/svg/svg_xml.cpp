#include "svg/svg_xml.h"

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "svg/svg_safety.h"

namespace dlls {
namespace {

struct CtxtDeleter {
    void operator()(xmlParserCtxt *ctxt) const { xmlFreeParserCtxt(ctxt); }
};

}  // namespace

std::string trimSpace(const std::string &s) {
    const size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool isNonRenderingElement(const std::string &name) {
    static const std::set<std::string> names{
        "defs",           "clipPath", "mask",  "pattern",  "symbol", "marker", "linearGradient",
        "radialGradient", "filter",   "style", "metadata", "title",  "desc",   "script"};
    return names.count(name) > 0;
}

std::string xmlAttribute(xmlNode *node, const char *name) {
    xmlChar *value = xmlGetProp(node, reinterpret_cast<const xmlChar *>(name));
    if (!value) return {};
    std::string s(reinterpret_cast<const char *>(value));
    xmlFree(value);
    return s;
}

std::string xmlName(xmlNode *node) {
    return reinterpret_cast<const char *>(node->name);
}

std::string describeElement(xmlNode *node) {
    std::string id = xmlAttribute(node, "id");
    if (id.size() > 64) id.replace(64, std::string::npos, "...");
    std::string text = "<";
    text.append(xmlName(node));
    if (!id.empty()) text.append(" id=\"").append(id).append("\"");
    return text.append("> (line ").append(std::to_string(xmlGetLineNo(node))).append(")");
}

std::string serializeXml(xmlDoc *doc) {
    xmlChar *buffer = nullptr;
    int size = 0;
    xmlDocDumpMemory(doc, &buffer, &size);
    if (!buffer) throw Error(ErrorCode::OutOfMemory, "cannot serialize the SVG");
    std::string s(reinterpret_cast<const char *>(buffer), static_cast<size_t>(size));
    xmlFree(buffer);
    return s;
}

XmlDocPtr parseSvgXml(std::span<const uint8_t> svg) {
    if (svg.empty()) throw Error(ErrorCode::Parse, "the SVG is empty");
    if (svg.size() > kMaxSvgBytes)
        throw Error(ErrorCode::Limit,
                    "the SVG is larger than " + std::to_string(kMaxSvgBytes >> 20) + " MiB");
    xmlInitParser();  // idempotent; xmlCleanupParser is never called (it belongs to the host)
    std::unique_ptr<xmlParserCtxt, CtxtDeleter> ctxt(xmlNewParserCtxt());
    if (!ctxt) throw Error(ErrorCode::OutOfMemory, "cannot create an XML parser");
    // No network, no entity substitution, no DTD loading, no XInclude, no HUGE.
    const int options = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;
    XmlDocPtr doc(xmlCtxtReadMemory(ctxt.get(), reinterpret_cast<const char *>(svg.data()),
                                    static_cast<int>(svg.size()), "scene.svg", nullptr, options));
    if (!doc) {
        const xmlError *e = xmlCtxtGetLastError(ctxt.get());
        std::string message = e && e->message ? trimSpace(e->message) : "unknown error";
        throw Error(ErrorCode::Parse,
                    "malformed SVG (line " + std::to_string(e ? e->line : 0) + "): " + message);
    }
    if (doc->intSubset && (doc->intSubset->entities || doc->intSubset->pentities))
        throw Error(ErrorCode::Parse, "SVG declares XML entities, which are not accepted");
    xmlNode *root = xmlDocGetRootElement(doc.get());
    if (!root || std::strcmp(reinterpret_cast<const char *>(root->name), "svg") != 0)
        throw Error(ErrorCode::Parse, "the document's root element is not <svg>");
    return doc;
}

size_t removeRenderOutput(xmlNode *root) {
    std::vector<xmlNode *> output;
    // (Iterative: the document's depth is bounded later, by the walker, not yet here.)
    std::vector<xmlNode *> pending{root};
    while (!pending.empty()) {
        xmlNode *n = pending.back();
        pending.pop_back();
        if (n->type != XML_ELEMENT_NODE) continue;
        if (n != root && (xmlHasProp(n, reinterpret_cast<const xmlChar *>(kOutputMarker)) ||
                          xmlAttribute(n, "id") == kLegacyOutputLayerId)) {
            output.push_back(n);
            continue;  // (its subtree goes with it)
        }
        for (xmlNode *c = n->children; c; c = c->next) pending.push_back(c);
    }
    for (xmlNode *n : output) {
        xmlUnlinkNode(n);
        xmlFreeNode(n);
    }
    return output.size();
}

}  // namespace dlls
