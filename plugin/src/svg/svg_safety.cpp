#include "svg/svg_safety.h"

#include <glib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <vector>

#include "core/ascii.h"
#include "core/error.h"
#include "io/image_header.h"
#include "svg/svg_xml.h"

namespace dlls {
namespace {

constexpr const char *kXlink = "http://www.w3.org/1999/xlink";

bool isXInclude(xmlNode *n) {
    return n->ns && n->ns->href &&
           std::strstr(reinterpret_cast<const char *>(n->ns->href), "XInclude");
}

void setHref(xmlNode *n, const std::string &value) {
    if (xmlAttr *a = xmlHasNsProp(n, reinterpret_cast<const xmlChar *>("href"),
                                  reinterpret_cast<const xmlChar *>(kXlink)))
        xmlRemoveProp(a);
    xmlSetProp(n, reinterpret_cast<const xmlChar *>("href"),
               reinterpret_cast<const xmlChar *>(value.c_str()));
}

std::string base64(const std::vector<uint8_t> &bytes) {
    gchar *encoded = g_base64_encode(bytes.data(), bytes.size());
    std::string s(encoded);
    g_free(encoded);
    return s;
}

// A length attribute in CSS pixels: absolute units, and em and ex as librsvg's default font
// size (16 px, the larger reading of ex); 0 when relative (%) or unreadable.
double declaredLength(const std::string &text) {
    const std::string t = asciiLower(text);
    char *end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || !std::isfinite(v) || v <= 0) return 0;
    std::string unit(end);
    unit.erase(std::remove_if(unit.begin(), unit.end(),
                              [](char c) { return std::isspace(static_cast<unsigned char>(c)); }),
               unit.end());
    const std::map<std::string, double> perUnit{
        {"", 1},           {"px", 1},  {"in", 96}, {"cm", 96 / 2.54}, {"mm", 96 / 25.4},
        {"pt", 96.0 / 72}, {"pc", 16}, {"em", 16}, {"ex", 16}};
    const auto it = perUnit.find(unit);
    return it == perUnit.end() ? 0 : v * it->second;
}

// The size librsvg draws an SVG image at before placing it: its root's width and height, else
// (relative or absent) its viewBox's; 0 for a side neither says.
std::pair<double, double> declaredPixels(xmlDoc *doc) {
    xmlNode *root = xmlDocGetRootElement(doc);
    double w = declaredLength(xmlAttribute(root, "width")),
           h = declaredLength(xmlAttribute(root, "height"));
    std::string box = xmlAttribute(root, "viewBox");
    std::replace(box.begin(), box.end(), ',', ' ');
    double x = 0, y = 0, bw = 0, bh = 0;
    if (std::sscanf(box.c_str(), "%lf %lf %lf %lf", &x, &y, &bw, &bh) == 4) {
        if (w <= 0 && std::isfinite(bw) && bw > 0) w = bw;
        if (h <= 0 && std::isfinite(bh) && bh > 0) h = bh;
    }
    return {w, h};
}

}  // namespace

DataUrl decodeDataUrl(const std::string &url, size_t maxBytes, const std::string &what) {
    const size_t comma = url.find(',');
    if (comma == std::string::npos)
        throw Error(ErrorCode::Parse, what + ": a data: URL without data");
    const std::string header = asciiLower(url.substr(5, comma - 5));
    DataUrl out;
    out.mediaType = trimSpace(header.substr(0, header.find(';')));
    const bool isBase64 =
        header.size() >= 7 && header.compare(header.size() - 7, 7, ";base64") == 0;
    const std::string payload = url.substr(comma + 1);
    if (isBase64) {
        std::string compact;
        compact.reserve(payload.size());
        for (char c : payload)
            if (!std::isspace(static_cast<unsigned char>(c))) compact += c;
        if (compact.size() / 4 * 3 > maxBytes)
            throw Error(ErrorCode::Limit, what + ": embedded images exceed " +
                                              std::to_string(maxBytes >> 20) + " MiB");
        gsize length = 0;
        guchar *decoded = g_base64_decode(compact.c_str(), &length);
        out.bytes.assign(decoded, decoded + length);
        g_free(decoded);
    } else {
        if (payload.size() > maxBytes)
            throw Error(ErrorCode::Limit, what + ": embedded images exceed " +
                                              std::to_string(maxBytes >> 20) + " MiB");
        GBytes *bytes =
            g_uri_unescape_bytes(payload.c_str(), gssize(payload.size()), nullptr, nullptr);
        if (!bytes) throw Error(ErrorCode::Parse, what + ": a malformed data: URL");
        gsize length = 0;
        const auto *data = static_cast<const uint8_t *>(g_bytes_get_data(bytes, &length));
        out.bytes.assign(data, data + length);
        g_bytes_unref(bytes);
    }
    return out;
}

std::vector<std::string> hrefsOf(xmlNode *n) {
    std::vector<std::string> out;
    for (const xmlChar *ns :
         {static_cast<const xmlChar *>(nullptr), reinterpret_cast<const xmlChar *>(kXlink)}) {
        xmlChar *x = ns ? xmlGetNsProp(n, reinterpret_cast<const xmlChar *>("href"), ns)
                        : xmlGetNoNsProp(n, reinterpret_cast<const xmlChar *>("href"));
        if (!x) continue;
        const std::string value = trimSpace(reinterpret_cast<const char *>(x));
        xmlFree(x);
        if (!value.empty()) out.push_back(value);
    }
    return out;
}

namespace {

// The url(...) references in a property value or style sheet: the "#id" targets go to
// `fragments`; the first reference to anything else is returned as written ("" when none).
std::string urlReferences(const std::string &value, std::vector<std::string> &fragments) {
    const std::string low = asciiLower(value);
    for (size_t p = low.find("url("); p != std::string::npos; p = low.find("url(", p + 4)) {
        size_t q = p + 4;
        while (q < value.size() && (std::isspace(static_cast<unsigned char>(value[q])) ||
                                    value[q] == '"' || value[q] == '\''))
            ++q;
        if (q >= value.size() || value[q] != '#') {
            const size_t end = value.find(')', p);
            return value.substr(p, end == std::string::npos ? std::string::npos : end - p + 1);
        }
        size_t e = q + 1;
        while (e < value.size() && value[e] != ')' && value[e] != '"' && value[e] != '\'' &&
               !std::isspace(static_cast<unsigned char>(value[e])))
            ++e;
        fragments.push_back(value.substr(q + 1, e - q - 1));
    }
    return {};
}

class Checker {
  public:
    Checker(const Confinement &files, SvgBudget &budget) : files_(files), budget_(budget) {}

    void run(xmlDoc *doc) {
        xmlNode *root = xmlDocGetRootElement(doc);
        walk(root, false);
        expand(root, 1);
    }

  private:
    struct Expansion {
        int depth = 1;
        size_t elements = 1;
    };

    void countElement(xmlNode *n) {
        if (++budget_.elements > kMaxSvgElements)
            throw Error(ErrorCode::Limit,
                        "the SVG has more than " + std::to_string(kMaxSvgElements) + " elements");
        size_t attributes = 0;
        for (xmlAttr *a = n->properties; a; a = a->next) ++attributes;
        if (attributes > kMaxSvgAttributesPerElement)
            throw Error(ErrorCode::Limit, describeElement(n) + " has " +
                                              std::to_string(attributes) +
                                              " attributes; the limit is " +
                                              std::to_string(kMaxSvgAttributesPerElement));
        budget_.attributes += attributes;
        if (budget_.attributes > kMaxSvgAttributes)
            throw Error(ErrorCode::Limit, "the SVG has more than " +
                                              std::to_string(kMaxSvgAttributes) + " attributes");
    }

    void countText(xmlNode *n, bool inText) {
        const size_t length =
            n->content ? std::strlen(reinterpret_cast<const char *>(n->content)) : 0;
        budget_.characterData += length;
        if (budget_.characterData > kMaxSvgCharacterData)
            throw Error(ErrorCode::Limit, "the SVG holds more than " +
                                              std::to_string(kMaxSvgCharacterData >> 20) +
                                              " MiB of text, style and metadata");
        if (!inText) return;
        budget_.textCharacters += length;
        if (budget_.textCharacters > kMaxSvgTextCharacters)
            throw Error(ErrorCode::Limit, "the SVG lays out more than " +
                                              std::to_string(kMaxSvgTextCharacters) +
                                              " characters of text");
    }

    void walk(xmlNode *first, bool inText) {
        for (xmlNode *n = first; n; n = n->next) {
            if (n->type == XML_TEXT_NODE || n->type == XML_CDATA_SECTION_NODE) {
                countText(n, inText);
                if (n->parent && xmlName(n->parent) == "style") checkStyleSheet(n);
                continue;
            }
            if (n->type != XML_ELEMENT_NODE) continue;
            countElement(n);
            checkElement(n);
            if (n->children) walk(n->children, inText || xmlName(n) == "text");
        }
    }

    void checkStyleSheet(xmlNode *text) {
        const std::string css = text->content ? reinterpret_cast<const char *>(text->content) : "";
        if (asciiLower(css).find("@import") != std::string::npos)
            throw Error(ErrorCode::Unsupported, "a style sheet " + describeElement(text->parent) +
                                                    " imports another (@import is not read)");
        std::vector<std::string> targets;
        const std::string external = urlReferences(css, targets);
        if (!external.empty())
            throw Error(ErrorCode::Unsupported, "a style sheet " + describeElement(text->parent) +
                                                    " refers outside the document: " + external);
        // A style sheet applies anywhere: its references count from the root.
        for (std::string &t : targets) references_[xmlDocGetRootElement(text->doc)].push_back(t);
    }

    void checkElement(xmlNode *n) {
        const std::string nm = xmlName(n);
        if (isXInclude(n))
            throw Error(ErrorCode::Parse,
                        "the SVG uses XInclude " + describeElement(n) + ", which is not accepted");
        const std::string id = xmlAttribute(n, "id");
        if (!id.empty()) ids_.emplace(id, n);
        std::vector<std::string> targets;
        struct Keep {  // the element's references, kept when there are any
            std::map<xmlNode *, std::vector<std::string>> &all;
            xmlNode *n;
            std::vector<std::string> &targets;
            ~Keep() {
                if (!targets.empty()) all[n] = std::move(targets);
            }
        } keep{references_, n, targets};
        for (xmlAttr *a = n->properties; a; a = a->next) {
            xmlChar *v = xmlNodeGetContent(reinterpret_cast<xmlNode *>(a));
            const std::string value = v ? reinterpret_cast<const char *>(v) : "";
            if (v) xmlFree(v);
            const std::string name = reinterpret_cast<const char *>(a->name);
            if (name == "href") continue;  // below
            const std::string external = urlReferences(value, targets);
            if (!external.empty())
                throw Error(ErrorCode::Unsupported, describeElement(n) +
                                                        " refers outside the document: " + name +
                                                        "=\"" + external + "\"");
        }
        if (nm == "feTurbulence") {
            const std::string s = trimSpace(xmlAttribute(n, "numOctaves"));
            char *end = nullptr;
            const double octaves = s.empty() ? 1 : std::strtod(s.c_str(), &end);
            if (!s.empty() && (end != s.c_str() + s.size() || !(octaves <= 9)))
                throw Error(ErrorCode::Limit, "feTurbulence numOctaves above 9 is not accepted " +
                                                  describeElement(n));
        }
        const std::vector<std::string> hrefs = hrefsOf(n);
        if (hrefs.empty()) return;
        if (nm == "image" || nm == "feImage") {
            // The plain href wins (SVG 2); both become one checked plain href.
            const std::string &href = hrefs[0];
            if (href[0] == '#') targets.push_back(href.substr(1));
            setHref(n, href[0] == '#' ? href : inlinedImage(href, n));
            return;
        }
        if (nm == "a") return;  // a link is never followed
        for (const std::string &href : hrefs) {
            if (href[0] == '#') {
                targets.push_back(href.substr(1));
                continue;
            }
            throw Error(ErrorCode::Unsupported,
                        describeElement(n) + " refers to another file (" +
                            (href.size() > 80 ? href.substr(0, 80) + "..." : href) +
                            "): only <image> may; embed the element instead");
        }
    }

    // Counts an image's pixels in the document's one budget (PNG and JPEG by their headers, SVG
    // by the size librsvg draws it at).
    void countImagePixels(int64_t pixels) {
        budget_.embeddedPixels += pixels;
        if (budget_.embeddedPixels > kMaxEmbeddedPixels)
            throw Error(ErrorCode::Limit, "the SVG's images hold more than " +
                                              std::to_string(kMaxEmbeddedPixels >> 20) +
                                              " Mpx in all");
    }

    // The image as a data: URL of checked bytes.
    std::string inlinedImage(const std::string &href, xmlNode *n) {
        const std::string what = "the image of " + describeElement(n);
        const size_t room = kMaxEmbeddedBytes - std::min(kMaxEmbeddedBytes, budget_.embeddedBytes);
        std::vector<uint8_t> bytes;
        Confinement inner;  // where an SVG image's own references resolve (data: only)
        std::string file;
        if (asciiLower(href.substr(0, 5)) == "data:") {
            DataUrl url = decodeDataUrl(href, room, what);
            bytes = std::move(url.bytes);
        } else {
            ConfinedFile f = readConfined(href, files_, room, what);
            bytes = std::move(f.bytes);
            file = f.path;
            inner.baseDir = std::filesystem::path(f.path).parent_path().string();
            inner.extraRoots = files_.extraRoots;
            inner.extraRoots.push_back(files_.baseDir);
        }
        budget_.embeddedBytes += bytes.size();
        if (budget_.embeddedBytes > kMaxEmbeddedBytes)
            throw Error(ErrorCode::Limit, what + ": embedded images exceed " +
                                              std::to_string(kMaxEmbeddedBytes >> 20) + " MiB");
        const ImageFormat format = sniffImageFormat(bytes);
        if (format == ImageFormat::Png || format == ImageFormat::Jpeg) {
            const ImageHeader header = readImageHeader(bytes, format, what);
            checkImageSize(header, kMaxEmbeddedImageSide, kMaxEmbeddedPixels, what);
            countImagePixels(header.width * header.height);
            return std::string(format == ImageFormat::Png ? "data:image/png;base64,"
                                                          : "data:image/jpeg;base64,") +
                   base64(bytes);
        }
        if (format != ImageFormat::Svg)
            throw Error(ErrorCode::Unsupported,
                        what + " is " + formatName(format) + "; images must be PNG, JPEG or SVG");
        if (budget_.nesting + 1 > kMaxSvgImageNesting)
            throw Error(ErrorCode::Limit, what + ": SVG images nest deeper than " +
                                              std::to_string(kMaxSvgImageNesting));
        if (!file.empty() && !budget_.openFiles.insert(file).second)
            throw Error(ErrorCode::Parse, what + ": " + file + " includes itself");
        XmlDocPtr doc = parseSvgXml(bytes);
        // librsvg draws an SVG image into a surface of its declared size: that size counts in
        // the document's pixel budget like a PNG's (a 500-byte scene had taken 6.9 GB).
        const auto [w, h] = declaredPixels(doc.get());
        if (w > double(kMaxEmbeddedImageSide) || h > double(kMaxEmbeddedImageSide))
            throw Error(ErrorCode::Limit, what + " declares " + formatNumber(w) + " x " +
                                              formatNumber(h) + " px; the most is " +
                                              std::to_string(kMaxEmbeddedImageSide) + " px a side");
        countImagePixels(int64_t(std::ceil(w)) * int64_t(std::ceil(h)));
        ++budget_.nesting;
        secureSvgDocument(doc.get(), inner, budget_);
        --budget_.nesting;
        if (!file.empty()) budget_.openFiles.erase(file);
        const std::string svg = serializeXml(doc.get());
        return "data:image/svg+xml;base64," + base64({svg.begin(), svg.end()});
    }

    // Depth and element count once every reference is expanded (what librsvg recurses
    // through), memoized per element; cycles refused.
    Expansion expand(xmlNode *n, int level) {
        if (level > kMaxSvgRenderDepth)
            throw Error(ErrorCode::Limit,
                        describeElement(n) + " nests deeper than " +
                            std::to_string(kMaxSvgRenderDepth) +
                            " levels once <use> and url() references are expanded");
        if (const auto it = memo_.find(n); it != memo_.end()) {
            if (level + it->second.depth - 1 > kMaxSvgRenderDepth)
                throw Error(ErrorCode::Limit,
                            describeElement(n) + " nests deeper than " +
                                std::to_string(kMaxSvgRenderDepth) +
                                " levels once <use> and url() references are expanded");
            return it->second;
        }
        if (!visiting_.insert(n).second)
            throw Error(ErrorCode::Parse, describeElement(n) + " is part of a circular reference");
        Expansion e;
        auto add = [&](xmlNode *child) {
            const Expansion c = expand(child, level + 1);
            e.depth = std::max(e.depth, 1 + c.depth);
            e.elements += c.elements;
            if (e.elements > kMaxSvgRenderedElements)
                throw Error(ErrorCode::Limit, "the SVG expands to more than " +
                                                  std::to_string(kMaxSvgRenderedElements) +
                                                  " elements through <use> and url() references");
        };
        for (xmlNode *c = n->children; c; c = c->next)
            if (c->type == XML_ELEMENT_NODE) add(c);
        if (const auto refs = references_.find(n); refs != references_.end())
            for (const std::string &id : refs->second)
                for (auto [t, end] = ids_.equal_range(id); t != end; ++t) add(t->second);
        visiting_.erase(n);
        memo_.emplace(n, e);
        return e;
    }

    const Confinement &files_;
    SvgBudget &budget_;
    std::multimap<std::string, xmlNode *> ids_;
    std::map<xmlNode *, std::vector<std::string>> references_;
    std::map<xmlNode *, Expansion> memo_;
    std::set<xmlNode *> visiting_;
};

}  // namespace

void secureSvgDocument(xmlDoc *doc, const Confinement &files, SvgBudget &budget) {
    Checker(files, budget).run(doc);
}

}  // namespace dlls
