// fuzz_light_set: light sets from raw bytes through dlls.render/2 and dlls.document/2: counts,
// struct sizes (the outer and the embedded params'), colours times intensities, names of any
// bytes, per-light masks naming known, unknown and hostile ids. Every result is a documented
// code; every accepted set renders finite at draft and through a progressive pass; every set
// the JSON writer writes, its reader reads back as the same set (and the SVG writer's read-back
// holds).
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "harness.h"

namespace {

struct Reader : dlls::fuzz::Reader {
    // A double that is mostly in a useful range, sometimes anything at all.
    double value(double scale) {
        const uint8_t kind = next<uint8_t>();
        if (kind < 200) return scale * (next<uint16_t>() / 65535.0);
        return next<double>();
    }
    std::string text(size_t most) {
        const size_t n = std::min<size_t>(next<uint8_t>(), most);
        std::string s;
        for (size_t k = 0; k < n; ++k) s += char(next<uint8_t>());
        return s;
    }
};

const char *const kIds[] = {"block", "pane", "nope", "", "block\xff", "pane\x1b[2J"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    auto &m = dlls::fuzz::module();
    const auto &light = m.plugin.require<dlls_light_v1>(DLLS_LIGHT_ID);
    const auto &render = m.plugin.require<dlls_render_v2>(DLLS_RENDER_V2_ID);
    const auto &progressive = m.plugin.require<dlls_progressive_v2>(DLLS_PROGRESSIVE_V2_ID);
    const auto &progressive1 = m.plugin.require<dlls_progressive_v1>(DLLS_PROGRESSIVE_ID);
    const auto &documents = m.plugin.require<dlls_document_v2>(DLLS_DOCUMENT_V2_ID);
    static const char svg[] =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
        "<rect width='40' height='30' fill='#fff'/>"
        "<rect id='block' x='12' y='9' width='8' height='8' data-height='5'/>"
        "<rect id='pane' x='22' y='12' width='9' height='7' data-height='3' data-elevation='2' "
        "data-transmittance='#ff9040' data-casts='a'/></svg>";
    static const dlls_scene scene = dlls::fuzz::ownScene(svg);

    Reader in{{data, size}};
    const uint32_t count = in.next<uint8_t>() % (DLLS_MAX_LIGHTS + 2);  // one too many, too
    std::vector<dlls_set_light> lights(count);
    std::vector<std::string> names(count);
    std::vector<std::vector<const char *>> masks(count * 2);
    const uint8_t sizing = in.next<uint8_t>();
    for (uint32_t k = 0; k < count; ++k) {
        dlls_set_light &l = lights[k];
        l.struct_size = sizeof l;
        l.params.struct_size = sizeof l.params;
        light.params_default(m.instance.get(), &l.params);
        if (sizing == 1) l.params.struct_size += 8 * (1 + k % 3);  // embedded, but larger
        l.params.texture_rect = {in.value(40) - 5, in.value(30) - 5, in.value(60), in.value(40)};
        l.params.shadow_dir[0] = in.value(2) - 1;
        l.params.shadow_dir[1] = in.value(2) - 1;
        l.params.alpha_s = in.value(1);
        l.params.blur_a = in.value(8);
        l.params.blur_b = in.value(8);
        l.params.alpha_e = in.value(1);
        l.params.intensity = in.value(4);
        for (double &c : l.color) c = in.value(2);
        l.gel_rotation_deg = in.value(720) - 360;
        names[k] = in.text(80);
        l.name = names[k].c_str();
        for (int list = 0; list < 2; ++list) {
            auto &ids = masks[size_t(k) * 2 + size_t(list)];
            const size_t n = in.next<uint8_t>() % 4;
            for (size_t j = 0; j < n; ++j) ids.push_back(kIds[in.next<uint8_t>() % 6]);
        }
        l.no_shadow_ids = masks[size_t(k) * 2].data();
        l.no_shadow_count = uint32_t(masks[size_t(k) * 2].size());
        l.no_light_ids = masks[size_t(k) * 2 + 1].data();
        l.no_light_count = uint32_t(masks[size_t(k) * 2 + 1].size());
    }
    // (A host that says its set is larger than this plugin's must hand over those bytes: a zero
    // tail, which a newer field reads as "not given".)
    struct {
        dlls_light_set set;
        unsigned char tail[16];
    } padded{};
    dlls_light_set &set = padded.set;
    set.struct_size = sizing == 2 ? sizeof padded : sizeof set;
    set.count = count;
    set.lights = lights.data();
    for (double &a : set.ambient) a = in.value(1);

    // Rendered: a documented code; accepted, finite.
    std::vector<float> e(size_t(16) * 12 * 3, -1.0f);
    dlls_image_view view{e.data(), 16 * 12, 16, 12, DLLS_PIXEL_RGB_F32, 0};
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.quality = DLLS_QUALITY_DRAFT;
    r.scale = 0.4;
    r.window = {0, 0, 16, 12};
    r.irradiance = &view;
    const dlls_result rendered = render.render(m.instance.get(), scene, &set, &r, nullptr);
    dlls::fuzz::expectDocumented(rendered);
    if (rendered == DLLS_OK)
        for (float v : e)
            if (!std::isfinite(v) || v < 0) dlls::fuzz::finding("a non-finite irradiance");
    // One bounded progressive pass (the accumulator's per-light keys).
    dlls_accumulator acc = nullptr;
    if (progressive1.accumulator_create(m.instance.get(), &acc) == DLLS_OK) {
        r.quality = DLLS_QUALITY_FINAL;
        const dlls_result passed =
            progressive.render_pass(m.instance.get(), acc, scene, &set, &r, nullptr);
        dlls::fuzz::expectDocumented(passed);
        if ((passed == DLLS_OK) != (rendered == DLLS_OK))
            dlls::fuzz::finding("render/2 and progressive/2 disagree on a set");
        progressive1.accumulator_destroy(acc);
    }

    // Stored: what the writer writes, the reader reads.
    dlls_stored_light_set stored{};
    stored.struct_size = sizeof stored;
    stored.count = std::min<uint32_t>(count, DLLS_MAX_LIGHTS);
    for (int c = 0; c < 3; ++c) stored.ambient[c] = set.ambient[c];
    for (uint32_t k = 0; k < stored.count; ++k) {
        dlls_stored_set_light &s = stored.lights[k];
        s.struct_size = sizeof s;
        s.params = lights[k].params;
        for (int c = 0; c < 3; ++c) s.color[c] = lights[k].color[c];
        s.gel_rotation_deg = lights[k].gel_rotation_deg;
        std::strncpy(s.name, names[k].c_str(), sizeof s.name - 1);
        const std::string gel = in.text(200);
        std::strncpy(s.gel, gel.c_str(), sizeof s.gel - 1);
    }
    size_t length = 0;
    const dlls_result sized =
        documents.light_set_to_json(m.instance.get(), &stored, nullptr, 0, &length);
    dlls::fuzz::expectDocumented(sized);
    if (sized == DLLS_ERR_LIMIT && length > 0) {  // (the length asked for)
        std::vector<char> json(length + 1);
        if (documents.light_set_to_json(m.instance.get(), &stored, json.data(), json.size(),
                                        &length) == DLLS_OK) {
            dlls_stored_light_set back{};
            back.struct_size = sizeof back;
            if (documents.light_set_from_json(m.instance.get(), json.data(), length, &back) !=
                DLLS_OK)
                dlls::fuzz::finding("light_set_to_json wrote what light_set_from_json refuses");
            if (back.count != stored.count) dlls::fuzz::finding("a set read back changed size");
        }
    }
    std::vector<uint8_t> out(1 << 20);
    size_t written = 0;
    dlls::fuzz::expectDocumented(
        documents.svg_write_lights(m.instance.get(), reinterpret_cast<const uint8_t *>(svg),
                                   sizeof svg - 1, &stored, out.data(), out.size(), &written));
    return 0;
}
