#include "scene/svg_object_batches.h"

#include <algorithm>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "svg/svg_xml.h"

namespace dlls {
namespace {

constexpr size_t kObjectsPerBatch = 32;
// What the shared elements may add up to over all batches (each batch holds its own copy).
constexpr size_t kSharedBytesBudget = size_t(64) << 20;

// The ids `text` names as url(#id).
void urlReferences(const std::string &text, std::unordered_set<std::string> &ids) {
    for (size_t at = text.find("url("); at != std::string::npos; at = text.find("url(", at)) {
        at += 4;
        while (at < text.size() && (text[at] == ' ' || text[at] == '"' || text[at] == '\''))
            ++at;
        if (at >= text.size() || text[at] != '#') continue;
        const size_t end = text.find_first_of(")\"' ", ++at);
        ids.insert(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
    }
}

std::string attributeText(xmlAttr *a) {
    xmlChar *value = xmlNodeListGetString(a->doc, a->children, 1);
    if (!value) return {};
    std::string s(reinterpret_cast<const char *>(value));
    xmlFree(value);
    return s;
}

// Every id an attribute (href="#id", url(#id) in any value) or a style sheet names.
void collectReferences(xmlNode *node, std::unordered_set<std::string> &ids) {
    for (xmlNode *n = node; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        for (xmlAttr *a = n->properties; a; a = a->next) {
            const std::string value = attributeText(a);
            if (std::string(reinterpret_cast<const char *>(a->name)) == "href") {
                const std::string target = trimSpace(value);
                if (!target.empty() && target[0] == '#') ids.insert(target.substr(1));
            }
            urlReferences(value, ids);
        }
        if (xmlName(n) == "style") {
            xmlChar *text = xmlNodeGetContent(n);
            if (text) {
                urlReferences(reinterpret_cast<const char *>(text), ids);
                xmlFree(text);
            }
        }
        if (n->children) collectReferences(n->children, ids);
    }
}

void outline(xmlNode *node, bool insideShared, const std::unordered_set<std::string> &referenced,
             SvgBatchPlan &out) {
    for (xmlNode *n = node; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        out.order[n] = out.order.size();
        const bool shared = !insideShared && (isNonRenderingElement(xmlName(n)) ||
                                              referenced.count(xmlAttribute(n, "id")) > 0);
        if (shared) out.shared.push_back(n);
        if (n->children) outline(n->children, insideShared || shared, referenced, out);
    }
}

size_t serializedSize(xmlNode *n) {
    xmlBuffer *buffer = xmlBufferCreate();
    if (!buffer) throw Error(ErrorCode::OutOfMemory, "cannot measure the SVG");
    xmlNodeDump(buffer, n->doc, n, 0, 0);
    const size_t size = size_t(xmlBufferLength(buffer));
    xmlBufferFree(buffer);
    return size;
}

struct DocDeleter {
    void operator()(xmlDoc *doc) const { xmlFreeDoc(doc); }
};

// One batch: objects [begin, end) and the shared elements outside them, in document order,
// each under empty shells of its ancestors.
std::string batchDocument(xmlDoc *doc, const std::vector<xmlNode *> &objects, size_t begin,
                          size_t end, const SvgBatchPlan &plan) {
    const std::unordered_set<const xmlNode *> mine(objects.begin() + std::ptrdiff_t(begin),
                                                   objects.begin() + std::ptrdiff_t(end));
    auto insideMine = [&](const xmlNode *n) {
        for (; n && n->type == XML_ELEMENT_NODE; n = n->parent)
            if (mine.count(n)) return true;
        return false;
    };
    std::vector<xmlNode *> items(objects.begin() + std::ptrdiff_t(begin),
                                 objects.begin() + std::ptrdiff_t(end));
    for (xmlNode *n : plan.shared)
        if (!insideMine(n)) items.push_back(n);
    std::sort(items.begin(), items.end(), [&](const xmlNode *a, const xmlNode *b) {
        return plan.order.at(a) < plan.order.at(b);
    });

    std::unique_ptr<xmlDoc, DocDeleter> batch(xmlNewDoc(doc->version));
    xmlNode *root = xmlDocGetRootElement(doc);
    if (!batch) throw Error(ErrorCode::OutOfMemory, "cannot build an SVG batch");
    xmlNode *batchRoot = xmlDocCopyNode(root, batch.get(), 2);  // attributes, namespaces
    if (!batchRoot) throw Error(ErrorCode::OutOfMemory, "cannot build an SVG batch");
    xmlDocSetRootElement(batch.get(), batchRoot);
    std::unordered_map<const xmlNode *, xmlNode *> shells{{root, batchRoot}};
    // A copy of n (deep: with its subtree) as the last child of `parent`, declaring only the
    // namespaces not already in scope there.
    auto append = [&](xmlNode *n, xmlNode *parent, bool deep) {
        xmlNode *copy = nullptr;
        if (xmlDOMWrapCloneNode(nullptr, doc, n, &copy, batch.get(), parent, deep ? 1 : 0, 0) != 0 ||
            !copy)
            throw Error(ErrorCode::OutOfMemory, "cannot build an SVG batch");
        xmlAddChild(parent, copy);
        return copy;
    };
    // The copy of `n` without its children, under the shells of its ancestors.
    auto shellOf = [&](auto &self, xmlNode *n) -> xmlNode * {
        if (const auto it = shells.find(n); it != shells.end()) return it->second;
        xmlNode *copy = append(n, self(self, n->parent), false);
        shells[n] = copy;
        return copy;
    };
    for (xmlNode *n : items) append(n, shellOf(shellOf, n->parent), true);
    return serializeXml(batch.get());
}

}  // namespace

SvgBatchPlan planObjectBatches(xmlDoc *doc, const std::vector<xmlNode *> &objects) {
    SvgBatchPlan plan;
    if (objects.empty()) return plan;
    xmlNode *root = xmlDocGetRootElement(doc);
    std::unordered_set<std::string> referenced;
    collectReferences(root, referenced);
    referenced.erase("");
    plan.order[root] = 0;  // the root is every batch's own, never shared
    outline(root->children, false, referenced, plan);
    size_t sharedBytes = 0;
    for (xmlNode *n : plan.shared) sharedBytes += serializedSize(n);
    size_t batches = (objects.size() + kObjectsPerBatch - 1) / kObjectsPerBatch;
    if (sharedBytes > 0) batches = std::clamp<size_t>(kSharedBytesBudget / sharedBytes, 1, batches);
    plan.objectsPerBatch = (objects.size() + batches - 1) / batches;
    return plan;
}

SvgObjectBatches batchObjects(xmlDoc *doc, const std::vector<xmlNode *> &objects,
                              const SvgBatchPlan &plan) {
    SvgObjectBatches out;
    out.objectsPerBatch = plan.objectsPerBatch;
    for (size_t begin = 0; begin < objects.size(); begin += out.objectsPerBatch)
        out.documents.push_back(batchDocument(
            doc, objects, begin, std::min(objects.size(), begin + out.objectsPerBatch), plan));
    return out;
}

}  // namespace dlls
