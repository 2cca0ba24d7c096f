// dlls-load-probe PLUGIN: prints the microseconds from before dlopen to a created instance. A
// program of its own that links only the SDK's loader, so nothing the plugin needs is loaded
// before the clock starts (dlls-bench, which links Cairo and librsvg, would hide their cost).
#include <dlls/cpp/dlls.hpp>

#include <chrono>
#include <cstdio>

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: dlls-load-probe PLUGIN\n");
        return 2;
    }
    try {
        const auto start = std::chrono::steady_clock::now();
        const dlls::Plugin plugin(argv[1]);
        const dlls::Instance instance(plugin);
        const auto end = std::chrono::steady_clock::now();
        std::printf("%.1f\n", std::chrono::duration<double, std::micro>(end - start).count());
    } catch (const std::exception &e) {
        std::fprintf(stderr, "dlls-load-probe: %s\n", e.what());
        return 1;
    }
    return 0;
}
