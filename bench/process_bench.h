// process_bench.h: what a command line pays, measured as whole processes.
//   process  `dlls-demo render` of a sample to PNG at each level, alternating with
//            `rsvg-convert` drawing the same SVG at the same scale and crop (wall time and
//            peak RSS of each child)
//   load     a fresh process that dlopens the plugin, resolves dlls_entry and creates an
//            instance (dlls-load-probe PLUGIN: it links nothing the plugin loads)
//   write    one read-modify-write pass over two view-sized float RGBA buffers
//            (a = 0.5 b + a): the memory-bound floor a drag frame is compared with
#pragma once

#include <string>
#include <vector>

#include "bench_scene.h"

namespace bench {

struct ProcessRun {
    double ms = 0;
    double peakMiB = 0;  // the child's ru_maxrss
};

// Runs argv (stdout and stderr to /dev/null); throws std::runtime_error when it fails. Through
// the spawner when one was started (its peak RSS is then the program's own).
ProcessRun runProcess(const std::vector<std::string> &argv);
// The spawner: call first thing in main, while this process is small; stop before exiting.
void startSpawner();
void stopSpawner();

struct ProcessTiming {
    std::string quality;  // draft | preview | final
    ProcessRun dlls, rsvg;
    bool hasRsvg = false;
};

// Medians of `runs` alternating runs of dlls-demo and rsvg-convert (when on PATH) for the view.
std::vector<ProcessTiming> timeProcesses(const std::string &demo, const std::string &plugin,
                                         const BenchScene &scene, const View &view, int runs,
                                         const std::string &scratchDir);

// Median milliseconds of `runs` fresh processes of `probe plugin` (dlls-load-probe).
double timePluginLoad(const std::string &probe, const std::string &plugin, int runs);

// Median milliseconds of the write-limit pass over width x height pixels.
double timeWriteLimit(int width, int height, int runs);

}  // namespace bench
