#include "document/svg_light_metadata.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"
#include "svg/svg_xml.h"

namespace dlls {

namespace {

constexpr std::string_view kBlockOpen = "<metadata id=\"dlls-light\">";
constexpr std::string_view kBlockClose = "</metadata>";

void findLights(xmlNode *node, std::vector<xmlNode *> &found) {
    for (xmlNode *n = node; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        if (n->ns && n->ns->href &&
            std::strcmp(reinterpret_cast<const char *>(n->ns->href), kLightNamespace) == 0 &&
            std::strcmp(reinterpret_cast<const char *>(n->name), "light") == 0)
            found.push_back(n);
        findLights(n->children, found);
    }
}

std::string escapeText(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (char ch : s) {
        if (ch == '&')
            out += "&amp;";
        else if (ch == '<')
            out += "&lt;";
        else if (ch == '>')
            out += "&gt;";
        else
            out += ch;
    }
    return out;
}

// Offset just past the root element's start tag, and whether that tag is self-closing.
// Skips the prolog (BOM, XML declaration, comments, processing instructions, DOCTYPE).
size_t rootStartTagEnd(std::string_view s, bool &selfClosing) {
    size_t i = s.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    auto fail = []() -> size_t {
        throw Error(ErrorCode::Parse, "cannot find the SVG root element's start tag");
    };
    while (true) {
        i = s.find('<', i);
        if (i == std::string_view::npos) fail();
        if (s.compare(i, 4, "<!--") == 0) {
            i = s.find("-->", i + 4);
            if (i == std::string_view::npos) fail();
            i += 3;
        } else if (s.compare(i, 2, "<?") == 0) {
            i = s.find("?>", i + 2);
            if (i == std::string_view::npos) fail();
            i += 2;
        } else if (s.compare(i, 2, "<!") == 0) {  // DOCTYPE, maybe with an internal subset
            int depth = 0;
            for (++i; i < s.size(); ++i) {
                if (s[i] == '[')
                    ++depth;
                else if (s[i] == ']')
                    --depth;
                else if (s[i] == '>' && depth <= 0)
                    break;
            }
            if (i >= s.size()) fail();
            ++i;
        } else {
            break;
        }
    }
    char quote = 0;
    for (size_t k = i + 1; k < s.size(); ++k) {
        const char ch = s[k];
        if (quote) {
            if (ch == quote) quote = 0;
        } else if (ch == '"' || ch == '\'') {
            quote = ch;
        } else if (ch == '>') {
            selfClosing = s[k - 1] == '/';
            return k + 1;
        }
    }
    return fail();
}

// The root element's qualified name, from its start tag at `open` ('<').
std::string rootName(std::string_view s, size_t tagEnd) {
    size_t open = s.rfind('<', tagEnd);
    // rfind from the end lands on '<' of the start tag only if no '<' is inside attribute
    // values; attribute values cannot contain '<' in well-formed XML.
    size_t e = open + 1;
    while (e < s.size() && !std::strchr(" \t\r\n/>", s[e])) ++e;
    return std::string(s.substr(open + 1, e - open - 1));
}

// Where comments, CDATA sections and processing instructions lie: text that only looks like
// markup (a commented-out copy of the light's block must stay as it is).
std::vector<std::pair<size_t, size_t>> opaqueRanges(std::string_view s) {
    std::vector<std::pair<size_t, size_t>> ranges;
    for (size_t at = s.find('<'); at != std::string_view::npos; at = s.find('<', at + 1)) {
        for (const auto &[open, close] :
             {std::pair<std::string_view, std::string_view>{"<!--", "-->"},
              {"<![CDATA[", "]]>"},
              {"<?", "?>"}}) {
            if (s.compare(at, open.size(), open) != 0) continue;
            const size_t end = s.find(close, at + open.size());
            const size_t stop = end == std::string_view::npos ? s.size() : end + close.size();
            ranges.emplace_back(at, stop);
            at = stop - 1;
            break;
        }
    }
    return ranges;
}

bool insideOpaque(const std::vector<std::pair<size_t, size_t>> &ranges, size_t at) {
    const auto it = std::upper_bound(ranges.begin(), ranges.end(), std::pair{at, SIZE_MAX});
    return it != ranges.begin() && at < std::prev(it)->second;
}

// The light element's qualified name as the document spells it ("dlls:light", "light").
std::string lightQualifiedName(std::span<const uint8_t> svg) {
    XmlDocPtr doc = parseSvgXml(svg);
    std::vector<xmlNode *> found;
    findLights(xmlDocGetRootElement(doc.get()), found);
    if (found.size() != 1) return "";
    const xmlNs *ns = found[0]->ns;
    return ns && ns->prefix ? reinterpret_cast<const char *>(ns->prefix) + std::string(":light")
                            : std::string("light");
}

// Removes the one light element (by its qualified name, outside comments, CDATA and processing
// instructions), and its <metadata> parent when that holds nothing else but whitespace.
void removeForeignLight(std::string &text) {
    const std::string name =
        lightQualifiedName({reinterpret_cast<const uint8_t *>(text.data()), text.size()});
    if (name.empty()) return;
    size_t start = std::string::npos;
    const auto opaque = opaqueRanges(text);
    for (size_t at = text.find("<" + name); at != std::string::npos;
         at = text.find("<" + name, at + 1)) {
        if (insideOpaque(opaque, at)) continue;
        const char next = at + 1 + name.size() < text.size() ? text[at + 1 + name.size()] : 0;
        if (next == '>' || next == '/' || next == ' ' || next == '\t' || next == '\n' ||
            next == '\r') {
            start = at;
            break;
        }
    }
    if (start == std::string::npos) return;
    const size_t tagEnd = text.find('>', start);
    if (tagEnd == std::string::npos) return;
    size_t end = tagEnd + 1;
    if (text[tagEnd - 1] != '/') {
        const size_t close = text.find("</" + name + ">", tagEnd);
        if (close == std::string::npos) return;
        end = close + name.size() + 3;
    }
    // The enclosing metadata element, if the light is all it holds.
    const size_t open = text.rfind("<metadata", start);
    const size_t openEnd = open == std::string::npos ? open : text.find('>', open);
    const size_t closeMeta = text.find("</metadata>", end);
    auto blank = [&](size_t a, size_t b) { return text.find_first_not_of(" \t\r\n", a) >= b; };
    if (open != std::string::npos && openEnd < start && text[openEnd - 1] != '/' &&
        closeMeta != std::string::npos && blank(openEnd + 1, start) && blank(end, closeMeta)) {
        start = open;
        end = closeMeta + std::string("</metadata>").size();
    }
    while (start > 0 && (text[start - 1] == ' ' || text[start - 1] == '\t')) --start;
    if (start > 0 && text[start - 1] == '\n') --start;
    text.erase(start, end - start);
}

}  // namespace

std::optional<StoredLightSet> readSvgLightSet(std::span<const uint8_t> svg) {
    XmlDocPtr doc = parseSvgXml(svg);
    std::vector<xmlNode *> found;
    findLights(xmlDocGetRootElement(doc.get()), found);
    if (found.empty()) return std::nullopt;
    if (found.size() > 1)
        throw Error(ErrorCode::Parse, "the SVG stores " + std::to_string(found.size()) +
                                          " DLLS light elements; it must store at most one");
    xmlChar *content = xmlNodeGetContent(found[0]);
    const std::string json = content ? reinterpret_cast<const char *>(content) : "";
    xmlFree(content);
    return lightSetFromJson(json);
}

std::optional<StoredLight> readSvgLight(std::span<const uint8_t> svg) {
    const std::optional<StoredLightSet> set = readSvgLightSet(svg);
    if (!set) return std::nullopt;
    return singleLightOf(*set);
}

namespace {

std::optional<StoredLightSet> readBack(const std::string &text) {
    return readSvgLightSet({reinterpret_cast<const uint8_t *>(text.data()), text.size()});
}

// The document with its stored light(s) removed and, when json is given, that block stored.
std::string replaceStoredJson(std::span<const uint8_t> svg, const std::string *json) {
    std::string text(reinterpret_cast<const char *>(svg.data()), svg.size());
    // Remove the blocks this writer made, and only those (a foreign <metadata id="dlls-light">
    // that holds no DLLS light is someone else's): with the line break and indent before
    // them; a root this writer opened up from self-closing (the block right after its start
    // tag with no whitespace, right before its end tag) closes itself again.
    const std::string lightOpen =
        "<dlls:light xmlns:dlls=\"" + std::string(kLightNamespace) + "\">";
    const std::string lightClose = "</dlls:light>" + std::string(kBlockClose);
    // (Found once, and again only after the text changes: a document of many commented copies
    // costs one scan per block removed, not per copy.)
    auto opaque = opaqueRanges(text);
    for (size_t search = 0, at; (at = text.find(kBlockOpen, search)) != std::string::npos;) {
        const size_t inner = at + kBlockOpen.size();
        if (insideOpaque(opaque, at)) {  // a comment's or CDATA's copy stays
            search = inner;
            continue;
        }
        const size_t close = text.find(lightClose, inner);
        if (text.compare(inner, lightOpen.size(), lightOpen) != 0 || close == std::string::npos ||
            text.find('<', inner + lightOpen.size()) != close) {
            search = inner;  // not ours
            continue;
        }
        const size_t end = close + lightClose.size();
        bool selfClosing = false;
        const size_t rootEnd = rootStartTagEnd(text, selfClosing);
        const std::string endTag = "</" + rootName(text, rootEnd - 1) + ">";
        if (at == rootEnd && text.compare(end, endTag.size(), endTag) == 0) {
            text.replace(rootEnd - 1, end + endTag.size() - (rootEnd - 1), "/>");
            break;
        }
        size_t from = at;
        while (from > 0 && (text[from - 1] == ' ' || text[from - 1] == '\t')) --from;
        if (from > 0 && text[from - 1] == '\n') --from;
        text.erase(from, end - from);
        opaque = opaqueRanges(text);
        search = from;
    }
    // A light some other writer re-serialized (Inkscape moves the namespace to the root and
    // breaks the tags across lines): its element, and a metadata block left holding only it.
    if (readBack(text)) removeForeignLight(text);
    if (readBack(text))
        throw Error(ErrorCode::Unsupported,
                    "the SVG stores a DLLS light outside <metadata id=\"dlls-light\">; remove "
                    "it by hand before storing a new one");
    if (json) {
        const std::string block =
            std::string(kBlockOpen) + lightOpen + escapeText(*json) + lightClose;
        bool selfClosing = false;
        const size_t end = rootStartTagEnd(text, selfClosing);
        if (selfClosing) {  // no whitespace around the block: how removal knows to close it
            const std::string name = rootName(text, end - 1);
            text.replace(end - 2, 2, ">" + block + "</" + name + ">");
        } else {
            text.insert(end, "\n  " + block);
        }
    }
    return text;
}

}  // namespace

std::string writeSvgLight(std::span<const uint8_t> svg, const StoredLight *light) {
    readSvgLightSet(svg);  // the input must be well-formed, with at most one light element
    std::optional<std::string> json;
    if (light) json = lightToJson(*light);
    const std::string text = replaceStoredJson(svg, json ? &*json : nullptr);
    // Read back: exactly the light written (or none).
    const std::optional<StoredLightSet> back = readBack(text);
    if (bool(back) != bool(light) || (light && !(singleLightOf(*back) == *light)))
        throw Error(ErrorCode::Internal, "the SVG with the stored light does not read back");
    return text;
}

std::string writeSvgLightSet(std::span<const uint8_t> svg, const StoredLightSet *set) {
    const std::optional<StoredLightSet> stored = readSvgLightSet(svg);
    // What the document already says is left as it is (an older one-light form included).
    if (set && stored && *stored == *set) return {svg.begin(), svg.end()};
    if (!set && !stored) return {svg.begin(), svg.end()};
    std::optional<std::string> json;
    if (set) json = lightSetToJson(*set);
    const std::string text = replaceStoredJson(svg, json ? &*json : nullptr);
    const std::optional<StoredLightSet> back = readBack(text);
    if (bool(back) != bool(set) || (set && !(*back == *set)))
        throw Error(ErrorCode::Internal, "the SVG with the stored lights does not read back");
    return text;
}

}  // namespace dlls
