#include "process_bench.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <dlls/cpp/dlls.hpp>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "timing.h"

namespace bench {
namespace {

using Clock = std::chrono::steady_clock;

std::string number(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

bool onPath(const std::string &program) {
    const char *path = std::getenv("PATH");
    std::stringstream folders(path ? path : "");
    for (std::string dir; std::getline(folders, dir, ':');)
        if (!dir.empty() && access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    return false;
}

}  // namespace

namespace {

// Runs argv to completion: wall time, the child's ru_maxrss (KiB) and its exit status.
struct Measured {
    double ms = 0, maxrssKiB = 0;
    int status = -1;
};

Measured measure(const std::vector<std::string> &argv) {
    std::vector<char *> args;
    for (const std::string &a : argv) args.push_back(const_cast<char *>(a.c_str()));
    args.push_back(nullptr);
    Measured m;
    const Clock::time_point start = Clock::now();
    const pid_t pid = fork();
    if (pid < 0) return m;
    if (pid == 0) {
        const int null = open("/dev/null", O_WRONLY);
        if (null >= 0) {
            dup2(null, 1);
            dup2(null, 2);
        }
        execvp(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) return m;
    m.ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    m.maxrssKiB = double(usage.ru_maxrss);
    m.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    return m;
}

bool readAll(int fd, void *data, size_t n) {
    auto *p = static_cast<char *>(data);
    while (n > 0) {
        const ssize_t got = read(fd, p, n);
        if (got <= 0) return false;
        p += got;
        n -= size_t(got);
    }
    return true;
}

bool writeAll(int fd, const void *data, size_t n) {
    const auto *p = static_cast<const char *>(data);
    while (n > 0) {
        const ssize_t put = write(fd, p, n);
        if (put <= 0) return false;
        p += put;
        n -= size_t(put);
    }
    return true;
}

// The spawner: a child forked before the bench grows, which forks the measured programs. A
// child's ru_maxrss counts the memory it had between fork and exec (Linux keeps it across
// exec), so forking them from the bench itself would report the bench's own size.
struct Spawner {
    pid_t pid = -1;
    int toChild = -1, fromChild = -1;
};
Spawner spawner;

}  // namespace

void startSpawner() {
    int request[2], reply[2];
    if (pipe(request) != 0 || pipe(reply) != 0) throw std::runtime_error("cannot pipe");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot fork");
    if (pid == 0) {
        close(request[1]);
        close(reply[0]);
        for (uint32_t count = 0; readAll(request[0], &count, sizeof count);) {
            std::vector<std::string> argv(count);
            for (std::string &a : argv) {
                uint32_t n = 0;
                if (!readAll(request[0], &n, sizeof n)) _exit(1);
                a.resize(n);
                if (n && !readAll(request[0], a.data(), n)) _exit(1);
            }
            const Measured m = measure(argv);
            if (!writeAll(reply[1], &m, sizeof m)) _exit(1);
        }
        _exit(0);
    }
    close(request[0]);
    close(reply[1]);
    spawner = {pid, request[1], reply[0]};
}

void stopSpawner() {
    if (spawner.pid < 0) return;
    close(spawner.toChild);
    close(spawner.fromChild);
    waitpid(spawner.pid, nullptr, 0);
    spawner = {};
}

ProcessRun runProcess(const std::vector<std::string> &argv) {
    Measured m;
    if (spawner.pid > 0) {
        const uint32_t count = uint32_t(argv.size());
        bool ok = writeAll(spawner.toChild, &count, sizeof count);
        for (const std::string &a : argv) {
            const uint32_t n = uint32_t(a.size());
            ok = ok && writeAll(spawner.toChild, &n, sizeof n) &&
                 writeAll(spawner.toChild, a.data(), n);
        }
        if (!ok || !readAll(spawner.fromChild, &m, sizeof m))
            throw std::runtime_error("the process spawner stopped");
    } else {
        m = measure(argv);
    }
    if (m.status != 0) {
        std::string line;
        for (const std::string &a : argv) line += a + " ";
        throw std::runtime_error("failed: " + line);
    }
    return {m.ms, m.maxrssKiB / 1024.0};
}

std::vector<ProcessTiming> timeProcesses(const std::string &demo, const std::string &plugin,
                                         const BenchScene &scene, const View &view, int runs,
                                         const std::string &scratchDir) {
    const std::string svg = scene.dir + "/scene.svg";
    const std::string out = scratchDir + "/process-" + scene.name + ".png";
    // The same crop for both: the view's canvas region at its scale.
    const double w = view.width / view.scale, h = view.height / view.scale;
    const std::string region =
        number(view.origin[0]) + "," + number(view.origin[1]) + "," + number(w) + "," + number(h);
    const std::vector<std::string> rsvg = {
        "rsvg-convert",
        "--zoom=" + number(view.scale),
        "--page-width=" + std::to_string(view.width),
        "--page-height=" + std::to_string(view.height),
        "--left=" + number(-(view.origin[0] - scene.canvasX) * view.scale),
        "--top=" + number(-(view.origin[1] - scene.canvasY) * view.scale),
        svg,
        "-o",
        scratchDir + "/process-" + scene.name + "-rsvg.png"};
    const bool hasRsvg = onPath("rsvg-convert");
    std::vector<ProcessTiming> timings;
    for (const char *quality : {"draft", "preview", "final"}) {
        const std::vector<std::string> dlls = {
            demo,        "--plugin", plugin,    "render",           svg,        "-o",  out,
            "--quality", quality,    "--scale", number(view.scale), "--region", region};
        std::vector<double> dllsMs, dllsRss, rsvgMs, rsvgRss;
        for (int r = 0; r < std::max(1, runs); ++r) {
            const ProcessRun d = runProcess(dlls);
            dllsMs.push_back(d.ms);
            dllsRss.push_back(d.peakMiB);
            if (hasRsvg) {
                const ProcessRun s = runProcess(rsvg);
                rsvgMs.push_back(s.ms);
                rsvgRss.push_back(s.peakMiB);
            }
        }
        ProcessTiming t;
        t.quality = quality;
        t.dlls = {median(dllsMs), median(dllsRss)};
        t.hasRsvg = hasRsvg;
        if (hasRsvg) t.rsvg = {median(rsvgMs), median(rsvgRss)};
        timings.push_back(t);
    }
    std::error_code ec;
    std::filesystem::remove(out, ec);
    std::filesystem::remove(scratchDir + "/process-" + scene.name + "-rsvg.png", ec);
    return timings;
}

double timePluginLoad(const std::string &probe, const std::string &plugin, int runs) {
    std::vector<double> ms;
    for (int r = 0; r < std::max(1, runs); ++r) {
        int pipeFds[2];
        if (pipe(pipeFds) != 0) throw std::runtime_error("cannot pipe");
        const pid_t pid = fork();
        if (pid < 0) throw std::runtime_error("cannot fork");
        if (pid == 0) {
            dup2(pipeFds[1], 1);
            close(pipeFds[0]);
            execl(probe.c_str(), probe.c_str(), plugin.c_str(), nullptr);
            _exit(127);
        }
        close(pipeFds[1]);
        char buffer[64] = {};
        const ssize_t n = read(pipeFds[0], buffer, sizeof buffer - 1);
        close(pipeFds[0]);
        int status = 0;
        waitpid(pid, &status, 0);
        if (n <= 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
            throw std::runtime_error("the load probe failed for " + plugin);
        ms.push_back(std::atof(buffer) / 1000.0);
    }
    return median(ms);
}

double timeWriteLimit(int width, int height, int runs) {
    const size_t n = size_t(width) * height * 4;
    std::vector<float> a(n, 1.0f), b(n, 2.0f);
    volatile float sink = 0;
    const double ms = medianMilliseconds(runs, [&] {
        float *pa = a.data();
        const float *pb = b.data();
        for (size_t k = 0; k < n; ++k) pa[k] = 0.5f * pb[k] + pa[k];
        sink = sink + pa[n / 2];
    });
    return ms;
}

}  // namespace bench
