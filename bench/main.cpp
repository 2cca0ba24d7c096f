// dlls-bench: time and error of every quality level, the progressive curve and two SVG peers,
// on the sample scenes, against a converged reference computed in the same run.
//
//   dlls-bench [--scenes a,b] [--size 1920x1080] [--runs 7] [--ref-samples 512]
//              [--csv docs/bench.csv] [--plot docs/bench.png] [--quick]
//
// Writes CSV rows scene,method,quality,samples,width,height,ms_median,rel_rmse,p99_err (and
// per-region errors to the --regions CSV) and a log-log plot of error against time.
#include <CLI/CLI.hpp>
#include <dlls/cpp/dlls.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "bench_scene.h"
#include "format.h"
#include "many_lights_bench.h"
#include "metrics.h"
#include "objects_bench.h"
#include "peers.h"
#include "plot.h"
#include "plugin_path.h"
#include "process_bench.h"
#include "relief_bench.h"
#include "timing.h"

namespace {

using bench::BenchScene;
using bench::number;
using bench::View;

struct Row {
    std::string scene, method, quality;
    uint32_t samples = 0;
    int width = 0, height = 0;
    double ms = 0;
    bool hasError = false;
    bench::ErrorStats error;
    double maxPassMs = 0;
};

struct Options {
    std::string plugin, samplesDir = DLLS_SOURCE_DIR "/samples";
    std::vector<std::string> scenes{"still-life", "poster", "low-sun", "overhead-spot"};
    std::string size = "1920x1080";
    int runs = 7;
    uint32_t refSamples = 512;
    std::string csv = DLLS_SOURCE_DIR "/docs/bench.csv";
    std::string regionsCsv = DLLS_SOURCE_DIR "/docs/bench-regions.csv";
    std::string plot = DLLS_SOURCE_DIR "/docs/bench.png";
    uint32_t threads = 0;
    bool quick = false;
    std::string scalingCsv;  // non-empty: also measure time against pixel count
    std::string processCsv = DLLS_SOURCE_DIR "/docs/bench-process.csv";
    // What to measure (the reference is always computed: every error needs it).
    std::vector<std::string> parts{
        "levels",  "drag",   "final-spp", "reference-spp", "progressive", "gestures",    "peers",
        "process", "lights", "glass",     "objects",       "relief",      "relief-error"};
    std::string reliefCsv = DLLS_SOURCE_DIR "/docs/bench-relief.csv";
    std::string reliefErrorCsv = DLLS_SOURCE_DIR "/docs/bench-relief-error.csv";
    std::string lightsCsv = DLLS_SOURCE_DIR "/docs/bench-lights.csv";
    std::string glassCsv = DLLS_SOURCE_DIR "/docs/bench-glass.csv";
    std::string objectsCsv = DLLS_SOURCE_DIR "/docs/bench-objects.csv";
    std::string objectsPlot = DLLS_SOURCE_DIR "/docs/bench-objects.png";
    std::vector<int> objectCounts{1, 10, 100, 1000, 10000, 100000};
    bool has(const std::string &part) const {
        return std::find(parts.begin(), parts.end(), part) != parts.end();
    }
};

class SceneBench {
  public:
    SceneBench(const dlls::Instance &instance, const BenchScene &s, const View &v, const Options &o)
        : instance_(instance),
          api_(instance),
          s_(s),
          view_(v),
          options_(o),
          scene_(api_.loadScene(s.svg.data(), s.svg.size(), s.dir.c_str())) {
        if (!s.gelPath.empty()) gel_ = api_.loadGel(s.gelPath);
    }

    dlls_render_request request(uint32_t quality, uint32_t samples, std::vector<float> &out,
                                dlls_image_view &view) const {
        out.assign(size_t(view_.width) * view_.height * 3, 0.0f);
        view = {out.data(),   int64_t(view_.width) * 12, view_.width,
                view_.height, DLLS_PIXEL_RGB_F32,        0};
        dlls_render_request r =
            bench::viewRequest(view_, quality, {0, 0, view_.width, view_.height}, options_.threads);
        r.samples = samples;
        r.seed = 7;
        r.irradiance = &view;
        return r;
    }

    const dlls::Gel *gel() const { return gel_.get() ? &gel_ : nullptr; }

    dlls_render_stats render(const dlls::Scene &scene, const dlls_light_params &light,
                             uint32_t quality, uint32_t samples, std::vector<float> &out) const {
        dlls_image_view view;
        const dlls_render_request r = request(quality, samples, out, view);
        return api_.render(scene, light, gel(), r);
    }

    void run(std::vector<Row> &rows, bench::Panel &panel) {
        const int w = view_.width, h = view_.height;
        std::fprintf(stderr, "%s: reference (%u spp) ...\n", s_.name.c_str(), options_.refSamples);
        std::vector<float> reference, unshadowed, image;
        const dlls_render_stats refStats =
            render(scene_, s_.light, DLLS_QUALITY_REFERENCE, options_.refSamples, reference);
        // The same scene with every object flat, same samples: E/U is the sampled visibility.
        dlls_light_params flatLight = s_.light;
        flatLight.gel_height = refStats.gel_height;
        const dlls::Scene flat = flatScene();
        render(flat, flatLight, DLLS_QUALITY_REFERENCE, options_.refSamples, unshadowed);
        regions_ = bench::classifyRegions(reference, unshadowed, w);

        auto add = [&](const std::string &method, const std::string &quality, uint32_t samples,
                       double ms, const std::vector<float> *img, double maxPass = 0) {
            Row row{s_.name, method, quality, samples, w, h, ms, img != nullptr, {}, maxPass};
            if (img) row.error = bench::compare(*img, reference, regions_);
            rows.push_back(row);
            std::fprintf(stderr,
                         "  %-20s %-10s %6u spp %10.2f ms  rel %.5f  p99 %.5f  lit99 %.5f umbra99 "
                         "%.5f pen %.4f\n",
                         method.c_str(), quality.c_str(), samples, ms, row.error.relRmse,
                         row.error.p99, row.error.p99Lit, row.error.p99Umbra,
                         row.error.penumbraRelRmse);
            return row;
        };
        const char *names[] = {"draft", "preview", "final", "reference"};
        bench::Curve levels{"dlls-levels", {}}, finalSpp{"dlls-final-spp", {}},
            referenceSpp{"dlls-reference-spp", {}}, progressive{"dlls-progressive", {}},
            drag{"dlls-drag", {}};

        // The levels as a host calls them: one stateless render call each.
        for (uint32_t q = DLLS_QUALITY_DRAFT; q <= DLLS_QUALITY_FINAL && options_.has("levels");
             ++q) {
            dlls_render_stats st{};
            const double ms = bench::medianMilliseconds(
                options_.runs, [&] { st = render(scene_, s_.light, q, 0, image); });
            const Row r = add("dlls", names[q], st.samples, ms, &image);
            levels.points.push_back({ms, r.error.relRmse});
        }
        // Interactive: a shadow-handle drag (the direction alternates every frame) into one
        // accumulator at preview quality; the gel filter and masks stay cached.
        if (options_.has("drag")) {
            dlls::Accumulator acc(instance_);
            dlls_light_params a = s_.light, b = s_.light;
            const double turn = 2 * M_PI / 180;
            b.shadow_dir[0] = std::cos(turn) * a.shadow_dir[0] - std::sin(turn) * a.shadow_dir[1];
            b.shadow_dir[1] = std::sin(turn) * a.shadow_dir[0] + std::cos(turn) * a.shadow_dir[1];
            dlls_image_view view;
            dlls_render_request r = request(DLLS_QUALITY_PREVIEW, 0, image, view);
            acc.renderPass(scene_, b, gel(), r);
            int frame = 0;
            const double ms = bench::medianMilliseconds(std::max(9, options_.runs * 2), [&] {
                acc.renderPass(scene_, frame++ % 2 ? b : a, gel(), r);
            });
            acc.renderPass(scene_, a, gel(), r);
            const Row preview = add("dlls-drag", "preview", 0, ms, &image);
            // The same drag at draft quality (one half-resolution pass).
            dlls_render_request d = r;
            d.quality = DLLS_QUALITY_DRAFT;
            acc.renderPass(scene_, b, gel(), d);
            const double draftMs = bench::medianMilliseconds(std::max(9, options_.runs * 2), [&] {
                acc.renderPass(scene_, frame++ % 2 ? b : a, gel(), d);
            });
            acc.renderPass(scene_, a, gel(), d);
            const Row draft = add("dlls-drag", "draft", 0, draftMs, &image);
            drag.points = {{draftMs, draft.error.relRmse}, {ms, preview.error.relRmse}};
            // The rectangle moved by 1 % of its width, and the blur grown by 5 %, at draft.
            dlls_light_params rect = s_.light, blur = s_.light;
            rect.texture_rect.x += 0.01 * rect.texture_rect.width;
            blur.blur_a *= 1.05;
            blur.blur_b *= 1.05;
            for (const auto &[name, light] :
                 {std::pair{"dlls-drag-rect", &rect}, std::pair{"dlls-drag-blur", &blur}}) {
                const dlls_light_params *moved = light;  // (clang 14 captures no bindings)
                acc.renderPass(scene_, *moved, gel(), d);
                const double gestureMs = bench::medianMilliseconds(
                    std::max(9, options_.runs * 2),
                    [&] { acc.renderPass(scene_, frame++ % 2 ? *moved : a, gel(), d); });
                add(name, "draft", 0, gestureMs, nullptr);
            }
            // The memory-bound floor a drag frame is measured against, in the same run.
            const double probe = bench::timeWriteLimit(w, h, std::max(9, options_.runs * 2));
            add("write-limit", "-", 0, probe, nullptr);
            std::fprintf(stderr, "  drag preview / write limit: %.2f\n", ms / probe);
        }
        // Final with more or fewer penumbra samples.
        for (uint32_t spp : {16u, 32u, 128u, 256u}) {
            if ((options_.quick && spp > 32) || !options_.has("final-spp")) break;
            const double ms = bench::medianMilliseconds(std::max(1, options_.runs / 2), [&] {
                render(scene_, s_.light, DLLS_QUALITY_FINAL, spp, image);
            });
            const Row r = add("dlls-final-spp", "final", spp, ms, &image);
            finalSpp.points.push_back({ms, r.error.relRmse});
        }
        std::sort(finalSpp.points.begin(), finalSpp.points.end());
        // The reference estimator everywhere (the Monte Carlo baseline).
        for (uint32_t spp : {4u, 16u, 64u, 256u}) {
            if ((options_.quick && spp > 16) || !options_.has("reference-spp")) break;
            const int runs = spp >= 64 ? 1 : std::max(1, options_.runs / 3);
            const double ms = bench::medianMilliseconds(
                runs, [&] { render(scene_, s_.light, DLLS_QUALITY_REFERENCE, spp, image); });
            const Row r =
                add("dlls-reference-spp", spp == 256 ? "reference" : "reference", spp, ms, &image);
            referenceSpp.points.push_back({ms, r.error.relRmse});
        }
        if (options_.has("progressive")) runProgressive(rows, progressive, reference, add);
        if (options_.has("gestures")) runGestures(add);

        double art = 0, spot = 0;
        if (options_.has("peers")) {
            art = bench::timeLibrsvgArt(s_, view_, options_.runs);
            add("librsvg-art", "-", 0, art, nullptr);
            spot = bench::timeLibrsvgSpotLight(s_, view_, std::max(1, options_.runs / 2));
            add("librsvg-fespotlight", "-", 0, spot, nullptr);
        }

        panel.title = s_.name + " (" + std::to_string(w) + "x" + std::to_string(h) + ")";
        panel.curves = {levels, progressive, finalSpp, referenceSpp, drag};
        if (art > 0) panel.markers = {{"librsvg-art", art}, {"librsvg-fespotlight", spot}};
    }

  private:
    dlls::Scene flatScene() const {
        const auto &table = instance_.plugin().require<dlls_scene_v1>(DLLS_SCENE_ID);
        const dlls_scene_info info = api_.info(scene_);
        std::vector<std::string> ids;
        for (uint32_t i = 0; i < info.object_count; ++i) {
            dlls_object_info o{};
            o.struct_size = sizeof o;
            instance_.check(table.get_object(instance_.get(), scene_.get(), i, &o));
            ids.emplace_back(o.id);
        }
        std::vector<dlls_height_override> overrides;
        for (const std::string &id : ids) overrides.push_back({id.c_str(), 0, 0});
        return api_.loadScene(s_.svg.data(), s_.svg.size(), s_.dir.c_str(), overrides.data(),
                              uint32_t(overrides.size()));
    }

    template <class Add>
    void runProgressive(std::vector<Row> &, bench::Curve &curve, const std::vector<float> &,
                        Add &&add) {
        // Pass after pass into one accumulator, up to convergence (REFERENCE ceiling). Pass
        // times are medians over repeated runs of the whole sequence.
        const int repeats = options_.quick ? 1 : 3, maxPasses = options_.quick ? 6 : 48;
        std::vector<std::vector<double>> passMs;
        std::vector<std::vector<float>> images;
        std::vector<uint32_t> samples;
        for (int rep = 0; rep < repeats; ++rep) {
            dlls::Accumulator acc(instance_);
            std::vector<float> image;
            dlls_image_view view;
            const dlls_render_request r = request(DLLS_QUALITY_REFERENCE, 0, image, view);
            for (int pass = 0; pass < maxPasses; ++pass) {
                dlls_render_stats st{};
                const double ms = bench::medianMilliseconds(
                    1, [&] { st = acc.renderPass(scene_, s_.light, gel(), r); });
                if (int(passMs.size()) <= pass) passMs.emplace_back();
                passMs[size_t(pass)].push_back(ms);
                if (rep == 0) {
                    images.push_back(image);
                    samples.push_back(st.penumbra_samples);
                }
                if (st.converged) break;
            }
        }
        double total = 0, maxPass = 0;
        for (size_t p = 0; p < images.size(); ++p) {
            std::vector<double> &v = passMs[p];
            std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
            const double ms = v[v.size() / 2];
            total += ms;
            maxPass = std::max(maxPass, ms);
            const auto row = add("dlls-progressive", "pass-" + std::to_string(p + 1), samples[p],
                                 total, &images[p], ms);
            curve.points.push_back({total, row.error.relRmse});
        }
    }

    // Progressive passes after each kind of gesture: one accumulator, a few passes into the
    // scene's light, then each gesture (applied and undone in turn, so the light stays near
    // the scene's) followed by passes. Reports the longest pass after each kind, the median
    // over repeats (no error: the reference is for the unchanged light).
    template <class Add>
    void runGestures(Add &&add) {
        struct Gesture {
            const char *name;
            void (*apply)(dlls_light_params &, double sign);
        };
        const Gesture gestures[] = {
            {"rect-move", [](dlls_light_params &l,
                             double k) { l.texture_rect.x += k * 0.02 * l.texture_rect.width; }},
            {"rect-grow",
             [](dlls_light_params &l, double k) { l.texture_rect.width *= std::pow(1.05, k); }},
            {"blur", [](dlls_light_params &l, double k) { l.blur_a *= std::pow(1.2, k); }},
            {"shadow",
             [](dlls_light_params &l, double k) {
                 const double t = k * 2 * M_PI / 180, x = l.shadow_dir[0], y = l.shadow_dir[1];
                 l.shadow_dir[0] = std::cos(t) * x - std::sin(t) * y;
                 l.shadow_dir[1] = std::sin(t) * x + std::cos(t) * y;
             }},
            {"alpha-s",
             [](dlls_light_params &l, double k) {
                 l.alpha_s = std::clamp(l.alpha_s * std::pow(0.97, k), 0.05, 1.0);
             }},
        };
        const int repeats = options_.quick ? 1 : 3, passes = options_.quick ? 3 : 10;
        std::vector<std::vector<double>> worst(std::size(gestures));
        std::vector<float> image;
        dlls_image_view view;
        const dlls_render_request r = request(DLLS_QUALITY_REFERENCE, 0, image, view);
        dlls::Accumulator acc(instance_);
        dlls_light_params light = s_.light;
        for (int pass = 0; pass < passes; ++pass) acc.renderPass(scene_, light, gel(), r);
        for (int rep = 0; rep < repeats; ++rep)
            for (size_t g = 0; g < std::size(gestures); ++g) {
                gestures[g].apply(light, rep % 2 ? -1 : 1);
                double longest = 0;
                for (int pass = 0; pass < passes; ++pass)
                    longest = std::max(longest, bench::medianMilliseconds(1, [&] {
                                           acc.renderPass(scene_, light, gel(), r);
                                       }));
                worst[g].push_back(longest);
            }
        for (size_t g = 0; g < std::size(gestures); ++g) {
            std::vector<double> &v = worst[g];
            std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
            add("dlls-gesture", gestures[g].name, 0, v[v.size() / 2], nullptr, v[v.size() / 2]);
        }
    }

    const dlls::Instance &instance_;
    dlls::RenderApi api_;
    const BenchScene &s_;
    View view_;
    const Options &options_;
    dlls::Scene scene_;
    dlls::Gel gel_;
    std::vector<bench::Region> regions_;
};

// Time against pixel count: the first scene at 1, 4, 16 and 64 Mpx (square views), rendered
// as a host would beyond one call's budget: 1024 x 1024 windows, one render call each.
void runScaling(const dlls::Instance &instance, const BenchScene &s, const Options &o) {
    const dlls::RenderApi api(instance);
    const dlls::Scene scene = api.loadScene(s.svg.data(), s.svg.size(), s.dir.c_str());
    dlls::Gel gel;
    if (!s.gelPath.empty()) gel = api.loadGel(s.gelPath);
    std::ofstream csv(o.scalingCsv);
    if (!csv) throw std::runtime_error("cannot write " + o.scalingCsv);
    csv << "scene,quality,width,height,mpx,ms_median,ns_per_pixel\n";
    const int tile = 1024;
    std::vector<float> out(size_t(tile) * tile * 3);
    for (int side : {1024, 2048, 4096, 8192}) {
        if (o.quick && side > 2048) break;
        const View v = bench::fillView(s, side, side);
        for (uint32_t q : {DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
            const int runs = side >= 8192 ? 1 : 3;
            const double ms = bench::medianMilliseconds(runs, [&] {
                for (int y = 0; y < side; y += tile)
                    for (int x = 0; x < side; x += tile) {
                        dlls_image_view view{out.data(), int64_t(tile) * 12, tile,
                                             tile,       DLLS_PIXEL_RGB_F32, 0};
                        dlls_render_request r =
                            bench::viewRequest(v, q, {x, y, x + tile, y + tile}, o.threads);
                        r.irradiance = &view;
                        api.render(scene, s.light, s.gelPath.empty() ? nullptr : &gel, r);
                    }
            });
            const double mpx = double(side) * side / 1e6;
            std::fprintf(stderr, "scaling %s %5d^2 (%5.1f Mpx) %-8s %10.1f ms  %6.1f ns/px\n",
                         s.name.c_str(), side, mpx, q == DLLS_QUALITY_PREVIEW ? "preview" : "final",
                         ms, ms * 1e6 / (mpx * 1e6));
            csv << s.name << ',' << (q == DLLS_QUALITY_PREVIEW ? "preview" : "final") << ',' << side
                << ',' << side << ',' << mpx << ',' << ms << ',' << ms * 1e6 / (mpx * 1e6) << '\n';
        }
    }
}


// A drag frame's shadow direction: `base`'s turned by +-2 degrees, alternately.
void turnShadowForFrame(dlls_light_params &params, const dlls_light_params &base, int frame) {
    const double angle = (frame % 2 ? 2.0 : -2.0) * M_PI / 180;
    params.shadow_dir[0] =
        base.shadow_dir[0] * std::cos(angle) - base.shadow_dir[1] * std::sin(angle);
    params.shadow_dir[1] =
        base.shadow_dir[0] * std::sin(angle) + base.shadow_dir[1] * std::cos(angle);
}

// Coloured glass: the stained-glass sample (two lights, three tinted panes) against the same
// document without its data-transmittance (grey panes), one stateless call each, interleaved:
// what rendering each light per channel costs.
void runGlass(const dlls::Instance &instance, const Options &o, int width, int height) {
    std::ofstream csv(o.glassCsv);
    if (!csv) throw std::runtime_error("cannot write " + o.glassCsv);
    csv << "scene,quality,width,height,ms_tinted,ms_grey,ratio\n";
    const dlls::RenderApi api(instance);
    const dlls::DocumentApi documents(instance);
    const std::string dir = o.samplesDir + "/two-lights";
    std::ifstream file(dir + "/scene.svg", std::ios::binary);
    const std::vector<char> tinted((std::istreambuf_iterator<char>(file)),
                                   std::istreambuf_iterator<char>());
    std::string grey(tinted.begin(), tinted.end());
    for (size_t at; (at = grey.find(" data-transmittance=\"")) != std::string::npos;)
        grey.erase(at, grey.find('"', at + 21) + 1 - at);
    const auto stored = documents.readSvgLights(tinted);
    if (!stored) throw std::runtime_error(dir + "/scene.svg stores no lights");
    dlls::LightSet set;
    for (size_t c = 0; c < 3; ++c) set.ambient[c] = stored->ambient[c];
    for (uint32_t k = 0; k < stored->count; ++k) {
        const dlls_stored_set_light &l = stored->lights[k];
        dlls_set_light &added =
            set.add(l.params, nullptr, {l.color[0], l.color[1], l.color[2]}, l.name);
        added.gel_rotation_deg = l.gel_rotation_deg;
    }
    const dlls::Scene tintedScene = api.loadScene(tinted.data(), tinted.size(), dir.c_str());
    const dlls::Scene greyScene = api.loadScene(grey.data(), grey.size(), dir.c_str());
    const dlls_scene_info info = api.info(tintedScene);
    View view;
    view.scale = std::min(width / info.canvas.width, height / info.canvas.height);
    view.width = int(info.canvas.width * view.scale);
    view.height = int(info.canvas.height * view.scale);
    view.origin[0] = info.canvas.x;
    view.origin[1] = info.canvas.y;
    std::vector<float> out(size_t(view.width) * view.height * 3);
    dlls_image_view v{out.data(),  int64_t(view.width) * 12, view.width,
                      view.height, DLLS_PIXEL_RGB_F32,       0};
    const int runs = std::max(3, o.runs);
    for (uint32_t q : {DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
        dlls_render_request r =
            bench::viewRequest(view, q, {0, 0, view.width, view.height}, o.threads);
        r.irradiance = &v;
        std::vector<double> tintedMs, greyMs;
        for (int run = 0; run < runs; ++run) {
            tintedMs.push_back(
                bench::medianMilliseconds(1, [&] { api.render(tintedScene, set, r); }));
            greyMs.push_back(bench::medianMilliseconds(1, [&] { api.render(greyScene, set, r); }));
        }
        const double a = bench::median(tintedMs), b = bench::median(greyMs);
        const char *name = q == DLLS_QUALITY_PREVIEW ? "preview" : "final";
        std::fprintf(stderr, "glass two-lights %s: tinted %.1f ms, grey %.1f ms (x%.2f)\n", name, a,
                     b, a / b);
        csv << "two-lights," << name << ',' << view.width << ',' << view.height << ',' << number(a)
            << ',' << number(b) << ',' << number(a / b) << '\n';
    }
    // A shadow drag on the first light (one accumulator, preview frames), tinted and grey.
    std::vector<double> dragMs[2];
    for (int run = 0; run < 3; ++run)
        for (int g = 0; g < 2; ++g) {
            const dlls::Scene &scene = g == 0 ? tintedScene : greyScene;
            dlls::LightSet frameSet = set;
            const dlls::Accumulator acc(instance);
            dlls_render_request r = bench::viewRequest(view, DLLS_QUALITY_PREVIEW,
                                                       {0, 0, view.width, view.height}, o.threads);
            r.irradiance = &v;
            acc.renderPass(scene, frameSet, r);  // the first frame builds everything
            const dlls_light_params base = frameSet[0].params;
            for (int f = 0; f < 14; ++f) {
                turnShadowForFrame(frameSet[0].params, base, f);
                dragMs[g].push_back(
                    bench::medianMilliseconds(1, [&] { acc.renderPass(scene, frameSet, r); }));
            }
        }
    for (auto &m : dragMs) std::nth_element(m.begin(), m.begin() + long(m.size() / 2), m.end());
    const double a = dragMs[0][dragMs[0].size() / 2], b = dragMs[1][dragMs[1].size() / 2];
    std::fprintf(stderr, "glass two-lights drag-preview: tinted %.2f ms, grey %.2f ms (x%.2f)\n", a,
                 b, a / b);
    csv << "two-lights,drag-preview," << view.width << ',' << view.height << ',' << number(a) << ','
        << number(b) << ',' << number(a / b) << '\n';
    bench::runManyLights(instance, o.quick, o.quick ? 1 : 3, o.threads, csv);
}

// The cost of several lights (dlls.render/2) on the first scene: its light and copies of it
// turned by 90 degrees each (their own shadows), as sets of 1, 2 and 4 lights, one stateless
// call each, against the same lights rendered alone (the sum of their one-light calls); and a
// shadow drag on the first light of a set of 1 and of 4 (one accumulator, preview: the other
// lights' passes stay cached). Runs are interleaved; ratios are within the run.
void runLights(const dlls::Instance &instance, const BenchScene &s, const View &view,
               const Options &o) {
    const dlls::RenderApi api(instance);
    const dlls::Scene scene = api.loadScene(s.svg.data(), s.svg.size(), s.dir.c_str());
    dlls::Gel gel;
    if (!s.gelPath.empty()) gel = api.loadGel(s.gelPath);
    std::ofstream csv(o.lightsCsv);
    if (!csv) throw std::runtime_error("cannot write " + o.lightsCsv);
    csv << "scene,quality,lights,width,height,ms_median,ratio_to_one,ms_alone,ratio_to_alone\n";
    std::vector<float> out(size_t(view.width) * view.height * 3);
    dlls_image_view v{out.data(),  int64_t(view.width) * 12, view.width,
                      view.height, DLLS_PIXEL_RGB_F32,       0};
    const std::array<double, 3> colors[4] = {
        {1, 1, 1}, {1, 0.6, 0.3}, {0.3, 0.5, 1}, {0.6, 1, 0.5}};
    std::vector<dlls_light_params> lights;
    for (int k = 0; k < 4; ++k) {
        dlls_light_params p = s.light;
        for (int t = 0; t < k; ++t) {  // turned by k x 90 degrees
            const double x = p.shadow_dir[0];
            p.shadow_dir[0] = -p.shadow_dir[1];
            p.shadow_dir[1] = x;
        }
        lights.push_back(p);
    }
    auto setOf = [&](int first, int count) {
        dlls::LightSet set;
        set.ambient.fill(s.light.ambient);
        for (int k = first; k < first + count; ++k)
            set.add(lights[size_t(k)], gel.get(), colors[k], "light-" + std::to_string(k + 1));
        return set;
    };
    auto median = [](std::vector<double> m) {
        std::nth_element(m.begin(), m.begin() + long(m.size() / 2), m.end());
        return m[m.size() / 2];
    };
    const int counts[3] = {1, 2, 4};
    const int runs = std::max(3, o.runs);
    for (uint32_t q : {DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
        std::vector<dlls::LightSet> sets, alone;
        for (int c : counts) sets.push_back(setOf(0, c));
        for (int k = 0; k < 4; ++k) alone.push_back(setOf(k, 1));
        dlls_render_request r =
            bench::viewRequest(view, q, {0, 0, view.width, view.height}, o.threads);
        r.irradiance = &v;
        r.seed = 7;
        std::vector<std::vector<double>> setMs(3), aloneMs(4);
        for (int run = 0; run < runs; ++run) {
            for (size_t c = 0; c < 3; ++c)
                setMs[c].push_back(
                    bench::medianMilliseconds(1, [&] { api.render(scene, sets[c], r); }));
            for (size_t k = 0; k < 4; ++k)
                aloneMs[k].push_back(
                    bench::medianMilliseconds(1, [&] { api.render(scene, alone[k], r); }));
        }
        const double one = median(setMs[0]);
        const char *name = q == DLLS_QUALITY_PREVIEW ? "preview" : "final";
        for (size_t c = 0; c < 3; ++c) {
            const double ms = median(setMs[c]);
            double sum = 0;
            for (int k = 0; k < counts[c]; ++k) sum += median(aloneMs[size_t(k)]);
            std::fprintf(stderr,
                         "lights %s %-8s %d light(s) %9.1f ms  x%.2f of one, x%.2f of the lights "
                         "alone (%.1f ms)\n",
                         s.name.c_str(), name, counts[c], ms, ms / one, ms / sum, sum);
            csv << s.name << ',' << name << ',' << counts[c] << ',' << view.width << ','
                << view.height << ',' << number(ms) << ',' << number(ms / one) << ',' << number(sum)
                << ',' << number(ms / sum) << '\n';
        }
    }
    // The drag: light 1's shadow turned by 2 degrees every frame, the others unchanged.
    const int frames = 14;
    std::vector<std::vector<double>> frameMs(2);
    for (int run = 0; run < 3; ++run)
        for (size_t c = 0; c < 2; ++c) {
            dlls::LightSet set = setOf(0, c == 0 ? 1 : 4);
            const dlls::Accumulator acc(instance);
            dlls_render_request r = bench::viewRequest(view, DLLS_QUALITY_PREVIEW,
                                                       {0, 0, view.width, view.height}, o.threads);
            r.irradiance = &v;
            acc.renderPass(scene, set, r);  // the first frame builds everything
            for (int f = 0; f < frames; ++f) {
                turnShadowForFrame(set[0].params, lights[0], f);
                frameMs[c].push_back(
                    bench::medianMilliseconds(1, [&] { acc.renderPass(scene, set, r); }));
            }
        }
    const double drag1 = median(frameMs[0]), drag4 = median(frameMs[1]);
    std::fprintf(stderr, "lights %s drag-preview: 1 light %.2f ms, 4 lights %.2f ms (x%.2f)\n",
                 s.name.c_str(), drag1, drag4, drag4 / drag1);
    csv << s.name << ",drag-preview,1," << view.width << ',' << view.height << ',' << number(drag1)
        << ",1,,\n";
    csv << s.name << ",drag-preview,4," << view.width << ',' << view.height << ',' << number(drag4)
        << ',' << number(drag4 / drag1) << ",,\n";
}

// What a command line pays: the plugin's load, then dlls-demo against rsvg-convert per sample
// and level, as whole processes (rows in the main CSV; peak memory in the process CSV).
void runProcesses(const dlls::Instance &instance, const dlls::RenderApi &api, const Options &o,
                  int width, int height, std::vector<Row> &rows,
                  std::vector<bench::Panel> &panels) {
    const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe");
    const std::string demo = (self.parent_path() / "dlls-demo").string();
    const std::string plugin = demo::findPlugin(o.plugin);
    const int runs = std::max(3, o.runs);
    std::ofstream csv(o.processCsv);
    if (!csv) throw std::runtime_error("cannot write " + o.processCsv);
    csv << "scene,quality,width,height,dlls_ms,dlls_peak_mib,rsvg_ms,rsvg_peak_mib,ratio,"
           "bytes_per_pixel\n";
    const double loadMs = bench::timePluginLoad((self.parent_path() / "dlls-load-probe").string(),
                                                plugin, std::max(9, 2 * o.runs));
    std::fprintf(stderr, "plugin load (dlopen + entry + instance): %.1f ms\n", loadMs);
    rows.push_back({"-", "plugin-load", "-", 0, 0, 0, loadMs, false, {}, 0});
    csv << "-,load,0,0," << number(loadMs) << ",,,,,\n";
    const std::string scratch = std::filesystem::temp_directory_path().string();
    for (size_t index = 0; index < o.scenes.size(); ++index) {
        const std::string &name = o.scenes[index];
        const BenchScene scene = bench::loadBenchScene(o.samplesDir, name, instance, api);
        const View view = bench::fillView(scene, width, height);
        for (const bench::ProcessTiming &t :
             bench::timeProcesses(demo, plugin, scene, view, runs, scratch)) {
            const double ratio = t.hasRsvg ? t.dlls.ms / t.rsvg.ms : 0;
            const double bytesPerPixel =
                t.dlls.peakMiB * 1048576.0 / (double(view.width) * view.height);
            std::fprintf(stderr,
                         "%s: process %-8s dlls-demo %7.1f ms %6.1f MiB   rsvg-convert %7.1f ms "
                         "%6.1f MiB   ratio %.2f\n",
                         name.c_str(), t.quality.c_str(), t.dlls.ms, t.dlls.peakMiB, t.rsvg.ms,
                         t.rsvg.peakMiB, ratio);
            rows.push_back({name,
                            "process-dlls-demo",
                            t.quality,
                            0,
                            view.width,
                            view.height,
                            t.dlls.ms,
                            false,
                            {},
                            0});
            // The plot marks the whole-process preview, against rsvg-convert's.
            if (t.quality == "preview" && index < panels.size()) {
                panels[index].markers.push_back({"process-dlls-demo", t.dlls.ms});
                if (t.hasRsvg) panels[index].markers.push_back({"process-rsvg-convert", t.rsvg.ms});
            }
            if (t.hasRsvg)
                rows.push_back({name,
                                "process-rsvg-convert",
                                t.quality,
                                0,
                                view.width,
                                view.height,
                                t.rsvg.ms,
                                false,
                                {},
                                0});
            csv << name << ',' << t.quality << ',' << view.width << ',' << view.height << ','
                << number(t.dlls.ms) << ',' << number(t.dlls.peakMiB) << ','
                << (t.hasRsvg ? number(t.rsvg.ms) : "") << ','
                << (t.hasRsvg ? number(t.rsvg.peakMiB) : "") << ','
                << (t.hasRsvg ? number(ratio) : "") << ',' << number(bytesPerPixel) << '\n';
        }
    }
}

}  // namespace

int main(int argc, char **argv) {
    Options o;
    CLI::App app("dlls-bench: time and error of the DLLS quality levels and SVG peers");
    app.add_option("--plugin", o.plugin, "path to libdlls.so (default: next to this program)");
    app.add_option("--samples", o.samplesDir, "the samples directory");
    app.add_option("--scenes", o.scenes, "scenes to run")->delimiter(',');
    app.add_option("--size", o.size, "view WxH (default 1920x1080)");
    app.add_option("--runs", o.runs, "repeated runs per median (default 7)");
    app.add_option("--ref-samples", o.refSamples,
                   "samples per pixel of the converged reference (512)");
    app.add_option("--threads", o.threads, "render threads (0 = one per core)");
    app.add_option("--csv", o.csv, "CSV output");
    app.add_option("--regions-csv", o.regionsCsv, "per-region error CSV output");
    app.add_option("--plot", o.plot, "PNG plot output");
    app.add_option("--scaling", o.scalingCsv,
                   "also time the first scene at 1, 4, 16, 64 Mpx into this CSV");
    app.add_option("--parts", o.parts,
                   "what to measure: levels,drag,final-spp,reference-spp,progressive,gestures,"
                   "peers,process,lights,glass,objects,relief,relief-error (default all)")
        ->delimiter(',');
    app.add_option("--lights-csv", o.lightsCsv,
                   "the cost of 1, 2 and 4 lights on the first scene (CSV)");
    app.add_option("--glass-csv", o.glassCsv,
                   "coloured glass: the stained-glass sample tinted and grey (CSV)");
    app.add_option("--process-csv", o.processCsv,
                   "whole-process timings (dlls-demo against rsvg-convert, plugin load) CSV");
    app.add_option("--objects-csv", o.objectsCsv, "CSV of the objects part");
    app.add_option("--relief-csv", o.reliefCsv, "shaped tops against flat ones (CSV)");
    app.add_option("--relief-error-csv", o.reliefErrorCsv,
                   "each level's error on the relief's closed-form cases (CSV)");
    app.add_option("--objects-plot", o.objectsPlot, "plot of the objects part");
    app.add_option("--objects", o.objectCounts, "object counts of the objects part")
        ->delimiter(',');
    app.add_flag("--quick", o.quick,
                 "small and fast (a smoke test): 320x200, 2 runs, 64 spp reference");
    CLI11_PARSE(app, argc, argv);
    if (o.quick) {
        if (app.count("--size") == 0) o.size = "320x200";
        if (app.count("--runs") == 0) o.runs = 2;
        if (app.count("--ref-samples") == 0) o.refSamples = 64;
        if (app.count("--objects") == 0) o.objectCounts = {1, 10, 100};
    }
    // Before anything grows: the measured programs are forked from this small child.
    if (o.has("process") || o.has("objects")) bench::startSpawner();
    struct StopSpawner {
        ~StopSpawner() { bench::stopSpawner(); }
    } stopSpawner;
    int width = 0, height = 0;
    if (std::sscanf(o.size.c_str(), "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0) {
        std::fprintf(stderr, "dlls-bench: error: --size must be WxH, got '%s'\n", o.size.c_str());
        return 2;
    }
    try {
        const dlls::Plugin plugin(demo::findPlugin(o.plugin));
        const dlls::Instance instance(plugin);
        const dlls::LightApi light(instance);
        const dlls::RenderApi api(instance);
        std::vector<Row> rows;
        std::vector<bench::Panel> panels;
        if (!o.scalingCsv.empty() && !o.scenes.empty())
            runScaling(instance, bench::loadBenchScene(o.samplesDir, o.scenes[0], instance, api),
                       o);
        if (o.has("lights") && !o.scenes.empty()) {
            const BenchScene first =
                bench::loadBenchScene(o.samplesDir, o.scenes[0], instance, api);
            runLights(instance, first, bench::fillView(first, width, height), o);
        }
        if (o.has("glass")) runGlass(instance, o, width, height);
        if (o.has("relief")) {
            std::ofstream csv(o.reliefCsv);
            if (!csv) throw std::runtime_error("cannot write " + o.reliefCsv);
            bench::runRelief(instance, o.quick, std::max(3, o.runs), o.threads, csv);
        }
        if (o.has("relief-error")) {
            std::ofstream errors(o.reliefErrorCsv);
            if (!errors) throw std::runtime_error("cannot write " + o.reliefErrorCsv);
            bench::runReliefErrors(instance, o.quick, o.threads, errors);
        }
        if (o.has("objects")) {
            bench::ObjectsBenchOptions objects;
            objects.width = width;
            objects.height = height;
            objects.runs = std::max(1, o.runs / 2);
            objects.threads = o.threads;
            objects.counts = o.objectCounts;
            const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe");
            objects.demo = (self.parent_path() / "dlls-demo").string();
            objects.plugin = demo::findPlugin(o.plugin);
            objects.csv = o.objectsCsv;
            objects.plot = o.objectsPlot;
            objects.scratchDir = std::filesystem::temp_directory_path().string();
            bench::runObjects(instance, objects);
        }
        const bool perScene = std::any_of(o.parts.begin(), o.parts.end(), [](const std::string &p) {
            return p != "process" && p != "lights" && p != "glass" && p != "objects" &&
                   p != "relief" && p != "relief-error";
        });
        for (const std::string &name : o.scenes) {
            if (!perScene) break;
            const BenchScene scene = bench::loadBenchScene(o.samplesDir, name, instance, api);
            const View view = bench::fillView(scene, width, height);
            SceneBench b(instance, scene, view, o);
            panels.emplace_back();
            b.run(rows, panels.back());
        }
        if (o.has("process")) runProcesses(instance, api, o, width, height, rows, panels);
        // A run of other parts alone (--parts lights) leaves the main CSVs and plot as they are.
        if (rows.empty()) return 0;
        std::ofstream csv(o.csv), regions(o.regionsCsv);
        if (!csv || !regions)
            throw std::runtime_error("cannot write " + o.csv + " or " + o.regionsCsv);
        csv << "scene,method,quality,samples,width,height,ms_median,rel_rmse,p99_err\n";
        regions
            << "scene,method,quality,samples,p99_err_lit,p99_err_umbra,penumbra_rel_rmse,pass_ms\n";
        for (const Row &r : rows) {
            csv << r.scene << ',' << r.method << ',' << r.quality << ',' << r.samples << ','
                << r.width << ',' << r.height << ',' << number(r.ms) << ','
                << (r.hasError ? number(r.error.relRmse) : "") << ','
                << (r.hasError ? number(r.error.p99) : "") << '\n';
            if (r.hasError)
                regions << r.scene << ',' << r.method << ',' << r.quality << ',' << r.samples << ','
                        << number(r.error.p99Lit) << ',' << number(r.error.p99Umbra) << ','
                        << number(r.error.penumbraRelRmse) << ',' << number(r.maxPassMs) << '\n';
        }
        bench::writeErrorTimePlot(panels, o.plot);
        std::fprintf(stderr, "wrote %s, %s, %s\n", o.csv.c_str(), o.regionsCsv.c_str(),
                     o.plot.c_str());
    } catch (const std::exception &e) {
        std::fprintf(stderr, "dlls-bench: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
