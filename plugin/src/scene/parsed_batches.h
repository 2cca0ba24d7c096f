// parsed_batches.h: a scene's batch documents (scene/svg_object_batches.h) kept as bytes, with
// those parsed at a time holding at most `budget` bytes of documents. librsvg holds a few
// kilobytes per parsed element, some twenty times its bytes; a document of any size keeps a
// bounded parse, and one whose batches all fit parses each once. Not thread-safe: the scene
// serializes its librsvg calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

typedef struct _RsvgHandle RsvgHandle;

namespace dlls {

// Parses a self-contained document (no base file: librsvg can open nothing from it).
// Throws Error(Parse) with librsvg's message.
RsvgHandle *parseSvgHandle(const std::string &document);

class ParsedBatches {
  public:
    ParsedBatches() = default;
    ParsedBatches(std::vector<std::string> documents, size_t budget);
    ~ParsedBatches();
    ParsedBatches(const ParsedBatches &) = delete;
    ParsedBatches &operator=(const ParsedBatches &) = delete;

    size_t size() const { return documents_.size(); }
    // Batch b parsed (now, or kept from an earlier call; the least recently used are dropped
    // beyond the budget). Valid until the next call.
    RsvgHandle *handle(size_t b);
    size_t parses() const { return parses_; }  // documents parsed so far

  private:
    std::vector<std::string> documents_;
    std::vector<RsvgHandle *> parsed_;  // per batch (null: not parsed now)
    std::vector<uint64_t> lastUse_;     // per batch
    std::vector<size_t> resident_;      // the batches parsed now
    size_t budget_ = 0, residentBytes_ = 0;
    uint64_t clock_ = 0;
    size_t parses_ = 0;
};

}  // namespace dlls
