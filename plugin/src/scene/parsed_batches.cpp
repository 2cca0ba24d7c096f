#include "scene/parsed_batches.h"

#include <gio/gio.h>
#include <librsvg/rsvg.h>

#include <algorithm>

#include "core/error.h"

namespace dlls {

RsvgHandle *parseSvgHandle(const std::string &document) {
    RsvgHandle *handle = rsvg_handle_new_with_flags(RSVG_HANDLE_FLAGS_NONE);  // never UNLIMITED
    GInputStream *stream = g_memory_input_stream_new_from_data(
        document.data(), static_cast<gssize>(document.size()), nullptr);
    GError *error = nullptr;
    const gboolean ok = rsvg_handle_read_stream_sync(handle, stream, nullptr, &error);
    g_object_unref(stream);
    if (!ok) {
        const std::string message = error ? error->message : "unknown error";
        if (error) g_error_free(error);
        g_object_unref(handle);
        throw Error(ErrorCode::Parse, "librsvg cannot load the SVG: " + message);
    }
    return handle;
}

ParsedBatches::ParsedBatches(std::vector<std::string> documents, size_t budget)
    : documents_(std::move(documents)),
      parsed_(documents_.size(), nullptr),
      lastUse_(documents_.size(), 0),
      budget_(budget) {}

ParsedBatches::~ParsedBatches() {
    for (RsvgHandle *h : parsed_)
        if (h) g_object_unref(h);
}

RsvgHandle *ParsedBatches::handle(size_t b) {
    lastUse_.at(b) = ++clock_;
    if (parsed_[b]) return parsed_[b];
    RsvgHandle *h = parseSvgHandle(documents_[b]);
    ++parses_;
    // (The one asked for stays, whatever its size.)
    while (!resident_.empty() && residentBytes_ + documents_[b].size() > budget_) {
        const auto oldest = std::min_element(
            resident_.begin(), resident_.end(),
            [&](size_t x, size_t y) { return lastUse_[x] < lastUse_[y]; });
        g_object_unref(parsed_[*oldest]);
        parsed_[*oldest] = nullptr;
        residentBytes_ -= documents_[*oldest].size();
        *oldest = resident_.back();
        resident_.pop_back();
    }
    resident_.push_back(b);
    residentBytes_ += documents_[b].size();
    parsed_[b] = h;
    return h;
}

}  // namespace dlls
