// harness.h: what every fuzz target shares: the real module loaded once through the public
// C ABI (as a host would), and a finding raised as an abort so libFuzzer (or the corpus
// replay) reports it with its input.
#pragma once

#include <dlls/cpp/dlls.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace dlls::fuzz {

struct Module {
    dlls::Plugin plugin{DLLS_PLUGIN_PATH};
    dlls::Instance instance{plugin};
};

inline Module &module() {
    static Module *m = new Module();  // never unloaded: the process ends with the run
    return *m;
}

[[noreturn]] inline void finding(const char *what) {
    std::fprintf(stderr, "dlls fuzz finding: %s\n", what);
    std::abort();
}

// A result code the ABI documents: anything else is a finding.
inline void expectDocumented(dlls_result r) {
    if (r < DLLS_OK || r > DLLS_ERR_INTERNAL || r == DLLS_ERR_INTERNAL)
        finding("an undocumented or internal result code");
}

// Fixed-size values from the input in turn (zero bytes past its end).
struct Reader {
    const uint8_t *data;
    size_t size, at = 0;
    template <class T>
    T next() {
        T v{};
        const size_t n = std::min(sizeof v, size - std::min(size, at));
        if (n > 0) std::memcpy(&v, data + at, n);
        at += sizeof v;
        return v;
    }
};

// A scene of a target's own (svg: a string literal), loaded once; a refusal is a finding.
template <size_t N>
dlls_scene ownScene(const char (&svg)[N]) {
    auto &m = module();
    const auto &scenes = m.plugin.require<dlls_scene_v1>(DLLS_SCENE_ID);
    dlls_scene_desc desc{};
    desc.struct_size = sizeof desc;
    desc.svg_data = reinterpret_cast<const uint8_t *>(svg);
    desc.svg_size = N - 1;
    dlls_scene s = nullptr;
    if (scenes.create(m.instance.get(), &desc, &s) != DLLS_OK) finding("the target's own scene");
    return s;
}

}  // namespace dlls::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
