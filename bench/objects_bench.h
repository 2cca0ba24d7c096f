// objects_bench.h: what the number of raised objects costs. Documents of N = 1 ... 100 000
// raised shapes at one view size, generated two ways (a city map of building footprints with
// heights; random circles and turned rectangles), each level rendered in one call (medians,
// ratios to N = 1 within the run), a shadow drag at preview (an accumulator, the direction
// turning by 2 degrees a frame), and each level as a whole dlls-demo process (wall time and
// peak RSS) beside rsvg-convert drawing the same SVG; under a sun (parallel rays) and a lamp
// (alpha_e 0.3).
#pragma once

#include <dlls/cpp/dlls.hpp>

#include <string>
#include <vector>

namespace bench {

// A document of `objects` raised shapes over a width x height canvas ("city" or "shapes").
std::string generatedDocument(const std::string &kind, int objects, int width, int height);

struct ObjectsBenchOptions {
    int width = 1920, height = 1080;
    int runs = 3;
    uint32_t threads = 0;
    std::vector<int> counts{1, 10, 100, 1000, 10000, 100000};
    std::string demo, plugin;   // dlls-demo and the plugin, for the process runs
    std::string csv, plot;
    std::string scratchDir;
};

// Writes the CSV (kind,light,objects,quality,width,height,ms_median,ratio_to_one,process_ms,
// process_peak_mib,rsvg_ms,rsvg_peak_mib) and a log-log plot of time against objects.
void runObjects(const dlls::Instance &instance, const ObjectsBenchOptions &options);

}  // namespace bench
