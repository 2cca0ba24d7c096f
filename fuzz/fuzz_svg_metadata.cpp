// fuzz_svg_metadata: the light stored in an SVG: read, store (it must read back as stored),
// and remove.
#include <cstring>
#include <vector>

#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    auto &m = dlls::fuzz::module();
    const auto &doc = m.plugin.require<dlls_document_v1>(DLLS_DOCUMENT_ID);
    const auto &light = m.plugin.require<dlls_light_v1>(DLLS_LIGHT_ID);
    dlls_stored_light found{};
    found.struct_size = sizeof found;
    found.params.struct_size = sizeof found.params;
    dlls_bool has = 0;
    const dlls_result read = doc.svg_read_light(m.instance.get(), data, size, &found, &has);
    dlls::fuzz::expectDocumented(read);
    if (read != DLLS_OK) return 0;
    dlls_stored_light stored{};
    stored.struct_size = sizeof stored;
    stored.params.struct_size = sizeof stored.params;
    light.params_default(m.instance.get(), &stored.params);
    std::memcpy(stored.gel, "gel.png", 8);
    for (const dlls_stored_light *l : {static_cast<const dlls_stored_light *>(&stored),
                                       static_cast<const dlls_stored_light *>(nullptr)}) {
        size_t need = 0;
        const dlls_result sized =
            doc.svg_write_light(m.instance.get(), data, size, l, nullptr, 0, &need);
        dlls::fuzz::expectDocumented(sized);
        if (sized != DLLS_ERR_LIMIT) continue;  // refused (e.g. a light outside the block)
        std::vector<uint8_t> out(need);
        if (doc.svg_write_light(m.instance.get(), data, size, l, out.data(), out.size(), &need) !=
            DLLS_OK)
            dlls::fuzz::finding("svg_write_light failed after telling its size");
        dlls_stored_light back{};
        back.struct_size = sizeof back;
        back.params.struct_size = sizeof back.params;
        dlls_bool again = 0;
        if (doc.svg_read_light(m.instance.get(), out.data(), out.size(), &back, &again) !=
                DLLS_OK ||
            bool(again) != bool(l))
            dlls::fuzz::finding("a stored light does not read back");
    }
    return 0;
}
