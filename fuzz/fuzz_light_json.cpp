// fuzz_light_json: light JSON read, as one light (dlls.document/1) and as a set
// (dlls.document/2); whatever reads must write and read back to the same light(s).
#include <cstring>
#include <string>

#include "harness.h"

namespace {

void roundTripSet(const uint8_t *data, size_t size) {
    auto &m = dlls::fuzz::module();
    const auto &doc = m.plugin.require<dlls_document_v2>(DLLS_DOCUMENT_V2_ID);
    static dlls_stored_light_set set, back;
    std::memset(&set, 0, sizeof set);
    set.struct_size = sizeof set;
    const dlls_result read =
        doc.light_set_from_json(m.instance.get(), reinterpret_cast<const char *>(data), size, &set);
    dlls::fuzz::expectDocumented(read);
    if (read != DLLS_OK) return;
    static char buffer[DLLS_MAX_LIGHT_JSON_BYTES * 4];
    size_t length = 0;
    if (doc.light_set_to_json(m.instance.get(), &set, buffer, sizeof buffer, &length) != DLLS_OK)
        dlls::fuzz::finding("a light set that was read cannot be written");
    std::memset(&back, 0, sizeof back);
    back.struct_size = sizeof back;
    if (doc.light_set_from_json(m.instance.get(), buffer, length, &back) != DLLS_OK ||
        std::memcmp(&back, &set, sizeof set) != 0)
        dlls::fuzz::finding("light-set JSON does not round-trip");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    roundTripSet(data, size);
    auto &m = dlls::fuzz::module();
    const auto &doc = m.plugin.require<dlls_document_v1>(DLLS_DOCUMENT_ID);
    dlls_stored_light light{};
    light.struct_size = sizeof light;
    light.params.struct_size = sizeof light.params;
    const dlls_result read =
        doc.light_from_json(m.instance.get(), reinterpret_cast<const char *>(data), size, &light);
    dlls::fuzz::expectDocumented(read);
    if (read != DLLS_OK) return 0;
    static char buffer[DLLS_MAX_LIGHT_JSON_BYTES * 2];
    size_t length = 0;
    if (doc.light_to_json(m.instance.get(), &light, buffer, sizeof buffer, &length) != DLLS_OK)
        dlls::fuzz::finding("a light that was read cannot be written");
    dlls_stored_light back{};
    back.struct_size = sizeof back;
    back.params.struct_size = sizeof back.params;
    if (doc.light_from_json(m.instance.get(), buffer, length, &back) != DLLS_OK ||
        std::memcmp(&back, &light, sizeof light) != 0)
        dlls::fuzz::finding("light JSON does not round-trip");
    return 0;
}
