// harness.h: what every fuzz target shares: the real module loaded once through the public
// C ABI (as a host would), and a finding raised as an abort so libFuzzer (or the corpus
// replay) reports it with its input.
#pragma once

#include <dlls/cpp/dlls.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

}  // namespace dlls::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
