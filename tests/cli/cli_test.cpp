// The command-line contract of dlls-demo (docs/cli.md).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <tuple>

#include "run_demo.h"

namespace {

using nlohmann::json;

json lightJson(const std::vector<std::string> &options) {
    std::vector<std::string> args{"light"};
    args.insert(args.end(), options.begin(), options.end());
    args.push_back("--json");
    const DemoResult r = runDemo(args);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return json::parse(r.out);
}

// One line on stderr, non-zero exit, nothing on stdout.
void expectOneLineError(const std::vector<std::string> &args, const std::string &needle) {
    const DemoResult r = runDemo(args);
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(CliLight, DefaultsArePointAtInfinity) {
    const json j = lightJson({});
    const double s = std::sqrt(1 - 0.8 * 0.8) / std::sqrt(2.0);
    EXPECT_NEAR(j["omega_l"][0].get<double>(), -s, 1e-15);
    EXPECT_NEAR(j["omega_l"][1].get<double>(), -s, 1e-15);
    EXPECT_DOUBLE_EQ(j["omega_l"][2].get<double>(), 0.8);
    EXPECT_TRUE(j["emitter_center"].is_null());
    EXPECT_TRUE(j["emitter_semi_axes"].is_null());
    EXPECT_TRUE(j["z_e"].is_null());
    EXPECT_TRUE(j["L_e_paper"].is_null());
    EXPECT_TRUE(j["L_e_exact"].is_null());
    EXPECT_EQ(j["center_irradiance_paper"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["gel_center"][2].get<double>(), 100);
    EXPECT_EQ(j["emitter_kind"], "point_at_infinity");
}

TEST(CliLight, FullLightMatchesTheEquations) {
    const json j = lightJson({"--rect", "-10,20,300,100", "--shadow-dir", "0,-2", "--alpha-s",
                              "0.5", "--blur", "12,6,30", "--alpha-e", "0.25", "--gel-height", "60",
                              "--intensity", "2", "--normalize", "paper"});
    const double tau = std::sqrt(3.0);
    EXPECT_NEAR(j["gel_center"][0].get<double>(), 140, 1e-12);
    EXPECT_NEAR(j["gel_center"][1].get<double>(), 70 + tau * 60, 1e-12);
    EXPECT_DOUBLE_EQ(j["gel_size"][0].get<double>(), 225);
    EXPECT_DOUBLE_EQ(j["z_e"].get<double>(), 240);
    EXPECT_NEAR(j["emitter_center"][1].get<double>(), 70 + tau * 240, 1e-9);
    EXPECT_DOUBLE_EQ(j["emitter_semi_axes"][0].get<double>(), 36);
    EXPECT_DOUBLE_EQ(j["emitter_semi_axes"][1].get<double>(), 18);
    const double le = 2 * 60 * 60 / (M_PI * 0.75 * 0.75 * 0.0625 * 72);
    EXPECT_NEAR(j["L_e_paper"].get<double>() / le, 1, 1e-12);
    const double ratio = j["center_irradiance_paper"].get<double>();
    EXPECT_NEAR(j["L_e_exact"].get<double>() * ratio / le, 1, 1e-12);
    EXPECT_GT(std::abs(ratio - 1), 1e-5);
    EXPECT_EQ(j["normalization"], "paper");
    EXPECT_EQ(j["normalization_factor"].get<double>(), 1.0);
}

TEST(CliLight, ExtremesPrintFiniteNumbers) {
    for (const char *alphaS : {"1", "1e-4", "1e-9"}) {
        for (const char *alphaE : {"0", "1e-12", "0.999999"}) {
            const json j = lightJson({"--alpha-s", alphaS, "--alpha-e", alphaE, "--blur", "5,5"});
            for (const auto &key : {"omega_l", "gel_center", "gel_size"})
                for (const auto &v : j[key]) EXPECT_TRUE(v.is_number()) << key;
            EXPECT_TRUE(j["center_irradiance_paper"].is_number());
        }
    }
}

TEST(CliLight, BadInputIsOneLineAndNonZero) {
    expectOneLineError({"light", "--alpha-s", "1.5", "--json"}, "alpha_s must be in (0, 1]");
    expectOneLineError({"light", "--alpha-s", "nan", "--json"}, "alpha_s must be a finite number");
    expectOneLineError({"light", "--alpha-s", "0.5x", "--json"},
                       "--alpha-s: '0.5x' is not a number");
    expectOneLineError({"light", "--alpha-e", "1", "--json"}, "alpha_e must be in [0, 1)");
    expectOneLineError({"light", "--rect", "0,0,10", "--json"}, "--rect: expected 4");
    expectOneLineError({"light", "--rect", "0,0,-10,10", "--json"},
                       "texture_rect.width must be > 0");
    expectOneLineError({"light", "--blur", "-1,2", "--json"}, "blur_a must be >= 0");
    expectOneLineError({"light", "--blur", "1,2,3,4", "--json"}, "--blur: expected 2 or 3");
    expectOneLineError({"light", "--shadow-dir", "0,0", "--json"}, "shadow_dir must not be zero");
    expectOneLineError({"light", "--gel-height", "-1", "--json"},
                       "--gel-height must be >= 0 (0: automatic), got '-1'");
    expectOneLineError({"light", "--normalize", "fast", "--json"}, "--normalize must be");
    expectOneLineError({"light", "--intensity", "-1", "--json"}, "intensity must be > 0");
    expectOneLineError({"light", "--bogus", "--json"}, "--bogus");
    expectOneLineError({"frobnicate"}, "unknown command 'frobnicate'");
    expectOneLineError({"--plugin", "/nonexistent.so", "light", "--json"}, "cannot load plugin");
}

}  // namespace

namespace {

const std::string kSceneDir = std::string(DLLS_SOURCE_DIR) + "/samples/still-life";

struct TempDir {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("dlls-render-" + std::to_string(::getpid()));
    TempDir() { std::filesystem::create_directories(path); }
    ~TempDir() { std::filesystem::remove_all(path); }
    std::string operator/(const std::string &name) const { return (path / name).string(); }
};

// `edit` loads the GTK editor module; without it (a partial install) the command says which
// files it looked for, in one line, and the other commands never needed it.
TEST(CliEdit, AMissingEditorModuleIsOneClearLine) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("dlls-cli-editor-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "bin");
    const auto demo = dir / "bin" / "dlls-demo";
    std::filesystem::copy_file(DLLS_DEMO_PATH, demo);
    const std::string plugin =
        (std::filesystem::path(DLLS_DEMO_PATH).parent_path() / "libdlls.so").string();
    const DemoResult r =
        runDemoAt(demo.string(), {"--plugin", plugin, "edit", kSceneDir + "/scene.svg"});
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(r.err,
              "dlls-demo: error: the editor module libdlls-demo-editor.so is not "
              "installed (looked for " +
                  (dir / "bin" / "libdlls-demo-editor.so").string() + ", " +
                  (dir / "bin" / ".." / "lib" / "dlls" / "libdlls-demo-editor.so").string() +
                  ")\n");
    const DemoResult light = runDemoAt(demo.string(), {"--plugin", plugin, "light"});
    EXPECT_EQ(light.status, 0) << light.err;
    std::filesystem::remove_all(dir);
}

TEST(CliRender, WritesThePngAndTheIrradianceExr) {
    TempDir dir;
    const DemoResult r = runDemo({"render", kSceneDir + "/scene.svg", "-o", dir / "out.png",
                                  "--irradiance", dir / "e.exr", "--quality", "draft", "--scale",
                                  "0.25", "--gel", kSceneDir + "/blinds.svg"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
    const std::string png = readFile(dir / "out.png"), exr = readFile(dir / "e.exr");
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    ASSERT_GT(exr.size(), 4u);
    EXPECT_EQ(static_cast<unsigned char>(exr[0]), 0x76);  // OpenEXR magic
}

// An image file's width and height (0, 0 when it cannot be read).
std::pair<uint32_t, uint32_t> imageSize(const std::string &path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return {0u, 0u};
    return {uint32_t(in->spec().width), uint32_t(in->spec().height)};
}

// Lights naming the same gel share one copy of it: sixteen lights under one gel hold about what
// one light does (sixteen 16 Mpx copies had taken 3.1 GB). The gel is an SVG, rasterized at
// 1024 texels a side (12 MiB as floats): sixteen copies would add some 180 MiB.
TEST(CliRender, LightsNamingOneGelShareIt) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("dlls-gels-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "gel.svg") << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 8 8'>"
                                      "<rect width='8' height='4' fill='#fc8'/></svg>";
    std::ofstream(dir / "scene.svg")
        << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
           "<rect width='40' height='30' fill='#fff'/></svg>";
    auto peakMiB = [&](int lights) {
        std::string set = "{\"format\":\"dlls.lights\",\"version\":1,\"lights\":[";
        for (int k = 0; k < lights; ++k)
            set += std::string(k ? "," : "") + "{\"name\":\"l" + std::to_string(k) +
                   "\",\"gel\":\"" + (dir / "gel.svg").string() +
                   "\",\"texture_rect\":[0,0,40,30]}";
        std::ofstream(dir / "lights.json") << set << "]}";
        const DemoResult r = runDemo(
            {"render", (dir / "scene.svg").string(), "--light", (dir / "lights.json").string(),
             "-o", (dir / "lit.png").string(), "--quality", "draft", "--report"});
        EXPECT_EQ(r.status, 0) << r.err;
        const size_t at = r.err.find("peak RSS ");
        return at == std::string::npos ? 1e9 : std::stod(r.err.substr(at + 9));
    };
    const double one = peakMiB(1), sixteen = peakMiB(16);
    EXPECT_LT(sixteen - one, 60) << one << " MiB with one light, " << sixteen << " with sixteen";
    fs::remove_all(dir);
}

TEST(CliRender, DpiRendersPhysicalDocumentsAtTheirSize) {
    TempDir dir;
    const std::string card = std::string(DLLS_SOURCE_DIR) + "/samples/business-card/scene.svg";
    // 85 x 55 mm at 96 dpi: 321.3 x 207.9 px; at 48 dpi half that.
    for (const auto &[dpi, w, h] : {std::tuple{"96", 322u, 208u}, {"48", 161u, 104u}}) {
        const DemoResult r =
            runDemo({"render", card, "-o", dir / "card.png", "--quality", "draft", "--dpi", dpi});
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(imageSize(dir / "card.png"), std::pair(w, h)) << dpi;
    }
    // A document in px (800 wide, viewBox as wide): 96 dpi is one pixel per unit.
    const DemoResult r = runDemo({"render", kSceneDir + "/scene.svg", "-o", dir / "s.png",
                                  "--quality", "draft", "--dpi", "24"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(imageSize(dir / "s.png").first, 200u);  // 800 units at a quarter
    expectOneLineError({"render", card, "-o", dir / "x.png", "--dpi", "96", "--scale", "2"},
                       "--scale, --dpi and --width/--height are alternatives");
    expectOneLineError({"render", card, "-o", dir / "x.png", "--dpi", "-3"},
                       "--dpi must be a finite number > 0");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST(CliRender, BadInputFailsWithoutClobberingTheOutput) {
    TempDir dir;
    {
        std::ofstream(dir / "keep.png") << "previous";
        std::ofstream(dir / "bad.svg") << "<svg xmlns='http://www.w3.org/2000/svg'><rect>";
        std::ofstream(dir / "laughs.svg")
            << "<!DOCTYPE svg [<!ENTITY a 'aaaaaaaa'><!ENTITY b '&a;&a;&a;&a;&a;&a;&a;&a;'>]>"
               "<svg xmlns='http://www.w3.org/2000/svg'><text>&b;</text></svg>";
        std::ofstream(dir / "huge.svg")
            << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 1e6 1e6'/>";
        std::ofstream(dir / "gel.png") << "not an image";
    }
    const std::string keep = dir / "keep.png", scene = kSceneDir + "/scene.svg";
    const std::vector<std::vector<std::string>> cases = {
        {"render", dir / "missing.svg", "-o", keep},
        {"render", dir / "bad.svg", "-o", keep},
        {"render", dir / "laughs.svg", "-o", keep},
        {"render", dir / "huge.svg", "-o", keep},
        {"render", scene, "-o", keep, "--gel", dir / "gel.png"},
        {"render", scene, "-o", keep, "--gel", dir / "nope.png"},
        {"render", scene, "-o", keep, "--scale", "-1"},
        {"render", scene, "-o", keep, "--scale", "1e9"},
        {"render", scene, "-o", keep, "--scale", "1e300"},
        {"render", scene, "-o", dir / "t.exr", "--region", "0,0,1e6,1e6", "--tile", "1024"},
        {"render", scene, "-o", dir / "t.exr", "--scale", "1e4", "--tile", "1024"},
        {"render", scene, "-o", keep, "--intensity", "1e308"},
        {"render", scene, "-o", keep, "--blur", "1e155,1e155"},
        {"render", scene, "-o", keep, "--quality", "ultra"},
        {"render", scene, "-o", keep, "--samples", "2.5"},
        {"render", scene, "-o", keep, "--alpha-s", "0"},
        {"render", scene, "-o", keep, "--gel-height", "10"},
        {"render", scene, "-o", dir / "out.jpg"},
        {"render", scene},
    };
    for (const auto &args : cases) {
        const DemoResult r = runDemo(args);
        EXPECT_NE(r.status, 0) << args[1];
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(readFile(keep), "previous") << args[1];
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "out.jpg"));
    // No temporary files are left behind.
    int files = 0;
    for (const auto &entry : std::filesystem::directory_iterator(dir.path))
        files += entry.is_regular_file();
    EXPECT_EQ(files, 5);
}

}  // namespace

namespace {

std::vector<float> readExr(const std::string &path, int &w, int &h, int &tile) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return {};
    const OIIO::ImageSpec &spec = in->spec();
    w = spec.width;
    h = spec.height;
    tile = spec.tile_width;
    std::vector<float> pixels(size_t(w) * h * spec.nchannels);
    in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
    return pixels;
}

TEST(CliRender, TiledRenderStreamsTheSameImage) {
    TempDir dir;
    const std::string scene = kSceneDir + "/scene.svg";
    std::vector<std::string> common = {
        "--quality", "final",    "--scale",      "0.4",    "--gel",     kSceneDir + "/blinds.svg",
        "--blur",    "3,1.5,20", "--shadow-dir", "1,0.35", "--alpha-s", "0.75"};
    std::vector<std::string> whole = {"render",          scene,          "-o",
                                      dir / "whole.exr", "--irradiance", dir / "whole-e.exr"};
    std::vector<std::string> tiled = {"render",          scene,          "-o",
                                      dir / "tiled.exr", "--irradiance", dir / "tiled-e.tif",
                                      "--tile",          "64",           "--report"};
    whole.insert(whole.end(), common.begin(), common.end());
    tiled.insert(tiled.end(), common.begin(), common.end());
    ASSERT_EQ(runDemo(whole).status, 0);
    const DemoResult r = runDemo(tiled);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("(20 tiles)"), std::string::npos) << r.err;  // 320 x 200 in 64-pixel tiles
    EXPECT_NE(r.err.find("peak RSS"), std::string::npos);
    for (const auto &[a, b] :
         {std::pair{"whole.exr", "tiled.exr"}, std::pair{"whole-e.exr", "tiled-e.tif"}}) {
        int wa = 0, ha = 0, ta = 0, wb = 0, hb = 0, tb = 0;
        const std::vector<float> pa = readExr(dir / a, wa, ha, ta),
                                 pb = readExr(dir / b, wb, hb, tb);
        ASSERT_EQ(wa, 320);
        ASSERT_EQ(ha, 200);
        ASSERT_EQ(wb, wa);
        ASSERT_EQ(hb, ha);
        EXPECT_EQ(tb, 64);  // a tiled file
        ASSERT_EQ(pa.size(), pb.size());
        double worst = 0;
        for (size_t i = 0; i < pa.size(); ++i)
            worst = std::max(worst, double(std::abs(pa[i] - pb[i])));
        // Irradiance bit for bit; the composite's art is rasterized per tile by Cairo, whose
        // anti-aliasing may differ by a fraction of an 8-bit level at tile seams.
        if (std::string(b) == "tiled.exr")
            EXPECT_LT(worst, 2e-3) << b;
        else
            EXPECT_EQ(worst, 0.0) << b;
    }
}

TEST(CliRender, TiledRenderRefusesUntiledFormatsAndBadTiles) {
    TempDir dir;
    const std::string scene = kSceneDir + "/scene.svg";
    for (const auto &args : std::vector<std::vector<std::string>>{
             {"render", scene, "-o", dir / "out.png", "--tile", "64"},
             {"render", scene, "-o", dir / "out.exr", "--tile", "50"},
             {"render", scene, "-o", dir / "out.exr", "--tile", "64", "--irradiance",
              dir / "e.png"},
             {"render", scene, "-o", dir / "out.png", "--scale", "40"},  // over one call's budget
             {"render", scene, "-o", dir / "out.exr", "--region", "0,0,-5,10"}}) {
        const DemoResult r = runDemo(args);
        EXPECT_NE(r.status, 0) << args.back();
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir.path));
}

}  // namespace

namespace {

TEST(CliStore, StoresTheLightThatRenderThenUses) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("dlls-store-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string svg = (dir / "scene.svg").string();
    {
        std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
                              "<rect width='40' height='30' fill='#fff'/>"
                              "<rect id='box' x='10' y='10' width='8' height='8' data-height='6'/>"
                              "</svg>";
    }
    DemoResult r = runDemo({"store", svg, "--alpha-s", "0.5", "--shadow-dir", "0,1", "--rect",
                            "0,0,20,30", "--ambient", "0"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = runDemo({"store", svg, "--print"});
    ASSERT_EQ(r.status, 0) << r.err;
    const json stored = json::parse(r.out);
    EXPECT_EQ(stored["alpha_s"], 0.5);
    EXPECT_EQ(stored["texture_rect"], json::parse("[0.0,0.0,20.0,30.0]"));
    // render without light options uses the stored light: the right half is dark (the
    // rectangle covers the left half), and explicit options override it.
    const std::string png = (dir / "out.exr").string();
    r = runDemo(
        {"render", svg, "-o", (dir / "e.png").string(), "--irradiance", png, "--quality", "draft"});
    ASSERT_EQ(r.status, 0) << r.err;
    auto in = OIIO::ImageInput::open(png);
    ASSERT_TRUE(in);
    std::vector<float> e(40 * 30 * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, e.data()));
    EXPECT_GT(e[(5 * 40 + 3) * 3], 0.5f);
    EXPECT_EQ(e[(5 * 40 + 35) * 3], 0.0f);
    // Removing restores the original bytes.
    r = runDemo({"store", svg, "--remove"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(svg).find("dlls-light"), std::string::npos);
    std::filesystem::remove_all(dir);
}

// Light options change only the fields they name, over the stored light (or a --light file,
// or with --ignore-stored-light the defaults): --ambient alone keeps the stored rectangle.
TEST(CliStore, OptionsChangeOnlyTheFieldsTheyName) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("dlls-fields-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string svg = (dir / "scene.svg").string();
    std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
                          "<rect width='40' height='30' fill='#fff'/></svg>";
    ASSERT_EQ(runDemo({"store", svg, "--rect", "0,0,20,30", "--intensity", "2"}).status, 0);
    const std::string exr = (dir / "e.exr").string();
    auto irradianceAt = [&](std::vector<std::string> args, int x) {
        std::vector<std::string> command = {
            "render",       svg, "-o",        (dir / "e.png").string(),
            "--irradiance", exr, "--quality", "draft"};
        command.insert(command.end(), args.begin(), args.end());
        const DemoResult r = runDemo(command, args.empty() ? "/dev/null" : (dir / "in").string());
        EXPECT_EQ(r.status, 0) << r.err;
        int w = 0, h = 0, tile = 0;
        return readExr(exr, w, h, tile)[size_t(15 * 40 + x) * 3];
    };
    std::ofstream(dir / "in") << "";
    EXPECT_NEAR(irradianceAt({"--ambient", "0.35"}, 5), 2.0, 0.01);  // the stored intensity
    EXPECT_EQ(irradianceAt({"--ambient", "0.35"}, 35), 0.0f);        // and rectangle
    EXPECT_NEAR(irradianceAt({"--ignore-stored-light"}, 35), 1.0, 0.01);
    // --light: a stored light's JSON (as store --print writes it), from a file or stdin.
    std::ofstream(dir / "light.json")
        << R"({"format":"dlls.light","version":1,"texture_rect":[20,0,20,30],"gel_height":0})";
    EXPECT_EQ(irradianceAt({"--light", (dir / "light.json").string()}, 5), 0.0f);
    EXPECT_NEAR(irradianceAt({"--light", (dir / "light.json").string()}, 35), 1.0, 0.01);
    std::filesystem::copy_file(dir / "light.json", dir / "in",
                               std::filesystem::copy_options::overwrite_existing);
    EXPECT_NEAR(irradianceAt({"--light", "-", "--intensity", "3"}, 35), 3.0, 0.01);
    expectOneLineError(
        {"render", svg, "-o", (dir / "x.png").string(), "--light", (dir / "missing.json").string()},
        "cannot read");
    std::ofstream(dir / "bad.json") << R"({"format":"dlls.light","version":1,"alpha_s":"x"})";
    expectOneLineError(
        {"render", svg, "-o", (dir / "x.png").string(), "--light", (dir / "bad.json").string()},
        "--light " + (dir / "bad.json").string() + ": ");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
    std::filesystem::remove_all(dir);
}

TEST(CliStore, HostileStoredLightIsOneLineAndLeavesTheFile) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("dlls-store-bad-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string svg = (dir / "scene.svg").string();
    const std::string text =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'><metadata>"
        "<x:light xmlns:x='urn:dlls:light:1'>{\"format\":\"dlls.light\",\"version\":1,"
        "\"alpha_s\":-4}</x:light></metadata></svg>";
    { std::ofstream(svg) << text; }
    expectOneLineError({"render", svg, "-o", (dir / "out.png").string()}, "alpha_s");
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
    expectOneLineError({"store", svg, "--alpha-s", "0.5"}, "alpha_s");
    EXPECT_EQ(readFile(svg), text);
    std::filesystem::remove_all(dir);
}

// A stored light's gel is read only inside the document's folder; store refuses to name one
// outside it (the document would not render anywhere else).
TEST(CliStore, StoredGelsStayInsideTheDocumentsFolder) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("dlls-store-gel-" + std::to_string(::getpid()));
    fs::create_directories(dir / "doc");
    fs::create_directories(dir / "elsewhere");
    const std::string gelSvg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 2 2'>"
        "<rect width='2' height='2' fill='#f00'/></svg>";
    std::ofstream(dir / "doc" / "gel.svg") << gelSvg;
    std::ofstream(dir / "elsewhere" / "gel.svg") << gelSvg;
    const std::string svg = (dir / "doc" / "scene.svg").string();
    std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
                          "<rect width='40' height='30' fill='#fff'/></svg>";
    const std::string original = readFile(svg);
    expectOneLineError({"store", svg, "--gel", (dir / "elsewhere" / "gel.svg").string()},
                       "outside");
    EXPECT_EQ(readFile(svg), original);
    DemoResult r = runDemo({"store", svg, "--gel", (dir / "doc" / "gel.svg").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    r = runDemo({"store", svg, "--print"});
    EXPECT_EQ(json::parse(r.out)["gel"], "gel.svg");
    r = runDemo({"render", svg, "-o", (dir / "ok.png").string(), "--quality", "draft"});
    EXPECT_EQ(r.status, 0) << r.err;
    // Metadata written by hand (or by an attacker) naming files outside: refused, unread.
    for (const std::string &gel : {std::string("../elsewhere/gel.svg"), std::string("/etc/passwd"),
                                   (dir / "elsewhere" / "gel.svg").string()}) {
        const std::string hostile =
            "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'><metadata>"
            "<x:light xmlns:x='urn:dlls:light:1'>{\"format\":\"dlls.light\",\"version\":1,"
            "\"gel\":\"" +
            gel + "\"}</x:light></metadata></svg>";
        std::ofstream(svg) << hostile;
        expectOneLineError({"render", svg, "-o", (dir / "bad.png").string(), "--quality", "draft"},
                           "outside the document's folder");
        EXPECT_FALSE(fs::exists(dir / "bad.png"));
    }
    fs::remove_all(dir);
}

// A host rendering a temporary copy (as Inkscape passes its effects one) names the original's
// folder with --base-dir: the stored light's relative gel and the document's images resolve
// there; --allow-dir adds a shared folder. Neither opens anything else.
TEST(CliRender, BaseAndAllowedFoldersForADocumentsCopy) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("dlls-base-" + std::to_string(::getpid()));
    fs::create_directories(dir / "doc");
    fs::create_directories(dir / "copy");
    fs::create_directories(dir / "library");
    std::ofstream(dir / "doc" / "gel.svg") << "<svg xmlns='http://www.w3.org/2000/svg' "
                                              "viewBox='0 0 2 2'><rect width='2' height='2' "
                                              "fill='#f00'/></svg>";
    std::ofstream(dir / "library" / "art.svg") << "<svg xmlns='http://www.w3.org/2000/svg' "
                                                  "viewBox='0 0 4 4'><rect width='4' height='4' "
                                                  "fill='#00f'/></svg>";
    const std::string svg = (dir / "doc" / "scene.svg").string();
    std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
                          "<rect width='40' height='30' fill='#fff'/>"
                          "<image href='../library/art.svg' width='4' height='4'/></svg>";
    // store measures the scene, so it needs the library too.
    expectOneLineError({"store", svg, "--gel", (dir / "doc" / "gel.svg").string()}, "outside");
    const DemoResult stored = runDemo({"store", svg, "--gel", (dir / "doc" / "gel.svg").string(),
                                       "--allow-dir", (dir / "library").string()});
    ASSERT_EQ(stored.status, 0) << stored.err;
    fs::copy_file(svg, dir / "copy" / "scene.svg");
    const std::string copy = (dir / "copy" / "scene.svg").string();
    const std::string out = (dir / "out.png").string();
    // The copy alone: its gel is not beside it; the image is outside every allowed folder.
    expectOneLineError({"render", copy, "-o", out, "--quality", "draft"}, "outside");
    expectOneLineError(
        {"render", copy, "-o", out, "--quality", "draft", "--base-dir", (dir / "doc").string()},
        "outside the document's folder");
    EXPECT_FALSE(fs::exists(out));
    const DemoResult r =
        runDemo({"render", copy, "-o", out, "--quality", "draft", "--base-dir",
                 (dir / "doc").string(), "--allow-dir", (dir / "library").string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
    // Storing into the copy names the gel relative to the original's folder.
    ASSERT_EQ(
        runDemo({"store", copy, "--gel", (dir / "doc" / "gel.svg").string(), "--alpha-s", "0.5",
                 "--base-dir", (dir / "doc").string(), "--allow-dir", (dir / "library").string()})
            .status,
        0);
    EXPECT_EQ(json::parse(runDemo({"store", copy, "--print"}).out)["gel"], "gel.svg");
    expectOneLineError({"render", copy, "-o", out, "--base-dir", (dir / "nowhere").string()},
                       "--base-dir");
    expectOneLineError({"render", copy, "-o", out, "--allow-dir", (dir / "nowhere").string()},
                       "--allow-dir");
    fs::remove_all(dir);
}

// Outputs: a read-only target is refused and kept; a missing folder is named; no temporary
// is left behind; the temporary's name is random (a link planted beside the target is never
// followed, checked by planting links under every name the old scheme would have used).
// store edits a document in place the way an editor saves: through a symbolic link to the
// file it names (the link stays a link), keeping the file's mode, and concurrent stores take
// turns (each of eight adds its light; seven had been lost).
// A stored name with control characters lists as one line, the characters escaped (a
// terminal escape and a newline had reached the terminal raw, forging a line).
TEST(CliStore, ListingEscapesControlCharactersInNames) {
    namespace fs = std::filesystem;
    const fs::path svg =
        fs::temp_directory_path() / ("dlls-list-" + std::to_string(::getpid()) + ".svg");
    std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
                          "<metadata id=\"dlls-light\"><dlls:light xmlns:dlls=\"urn:dlls:light:1\">"
                          "{\"format\":\"dlls.lights\",\"version\":1,\"ambient\":[0,0,0],"
                          "\"lights\":[{\"name\":\"a\\u001b[31m\\nb\\u0085\","
                          "\"texture_rect\":[0,0,40,30]}]}</dlls:light></metadata>"
                          "<rect width='40' height='30' fill='#fff'/></svg>";
    const DemoResult r = runDemo({"store", svg.string(), "--list"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("1 a\\x1b[31m\\x0ab\\xc2\\x85 color"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2) << r.out;  // ambient, the light
    for (unsigned char c : r.out) EXPECT_TRUE(c == '\n' || (c >= 0x20 && c != 0x7f)) << r.out;
    fs::remove(svg);
}

TEST(CliStore, KeepsLinksAndModesAndConcurrentStoresTakeTurns) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("dlls-store-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string real = (dir / "real.svg").string(), link = (dir / "link.svg").string();
    std::ofstream(real) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
                           "<rect width='40' height='30' fill='#fff'/></svg>";
    fs::permissions(real, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    fs::create_symlink("real.svg", link);
    DemoResult r = runDemo({"store", link, "--alpha-s", "0.5"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_NE(readFile(real).find("dlls:light"), std::string::npos);
    EXPECT_EQ(fs::status(real).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    std::string command;
    for (int k = 1; k <= 8; ++k)
        command += shellQuote(DLLS_DEMO_PATH) + " store " + shellQuote(link) +
                   " --add --name light" + std::to_string(k) + " >/dev/null 2>&1 & ";
    ASSERT_EQ(std::system((command + "wait").c_str()), 0);
    r = runDemo({"store", real, "--list"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (int k = 1; k <= 8; ++k)
        EXPECT_NE(r.out.find(" light" + std::to_string(k) + " "), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    fs::remove_all(dir);
}

TEST(CliStore, OutputsAreNeverWrittenThroughLinksOrOverReadOnlyFiles) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("dlls-out-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string svg = (dir / "scene.svg").string();
    std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
                          "<rect width='40' height='30' fill='#fff'/></svg>";
    const std::string locked = (dir / "locked.svg").string(),
                      lockedPng = (dir / "locked.png").string();
    std::ofstream(locked) << "keep me";
    std::ofstream(lockedPng) << "keep me";
    fs::permissions(locked, fs::perms::owner_read);
    fs::permissions(lockedPng, fs::perms::owner_read);
    expectOneLineError({"store", svg, "--alpha-s", "0.5", "-o", locked}, "read-only");
    expectOneLineError({"render", svg, "-o", lockedPng, "--quality", "draft"}, "read-only");
    EXPECT_EQ(readFile(locked), "keep me");
    EXPECT_EQ(readFile(lockedPng), "keep me");
    expectOneLineError({"store", svg, "--alpha-s", "0.5", "-o", (dir / "nodir" / "x.svg").string()},
                       "no such folder");
    expectOneLineError(
        {"render", svg, "-o", (dir / "nodir" / "x.png").string(), "--quality", "draft"},
        "no such folder");
    // Links where a predictable temporary would be: the victim stays untouched.
    const std::string victim = (dir / "victim").string();
    std::ofstream(victim) << "victim";
    for (int pid = 0; pid < 64; ++pid)
        fs::create_symlink(victim, dir / ("out.svg.tmp-" + std::to_string(pid)));
    DemoResult r = runDemo({"store", svg, "--alpha-s", "0.5", "-o", (dir / "out.svg").string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(victim), "victim");
    size_t temporaries = 0;
    for (const auto &entry : fs::directory_iterator(dir))
        temporaries += entry.path().filename().string().find(".tmp-") != std::string::npos &&
                       !fs::is_symlink(entry.symlink_status());
    EXPECT_EQ(temporaries, 0u);
    fs::permissions(locked, fs::perms::owner_all);
    fs::permissions(lockedPng, fs::perms::owner_all);
    fs::remove_all(dir);
}

}  // namespace

namespace {

// A PNG chunk's body ("" when absent), from the file's bytes.
std::string pngChunk(const std::string &png, const std::string &type) {
    for (size_t at = 8; at + 8 <= png.size();) {
        const auto *b = reinterpret_cast<const unsigned char *>(png.data() + at);
        const size_t length =
            (size_t(b[0]) << 24) | (size_t(b[1]) << 16) | (size_t(b[2]) << 8) | b[3];
        if (png.compare(at + 4, 4, type) == 0) return png.substr(at + 8, length);
        at += 12 + length;
    }
    return "";
}

uint32_t bigEndian(const std::string &s, size_t at) {
    const auto *b = reinterpret_cast<const unsigned char *>(s.data() + at);
    return (uint32_t(b[0]) << 24) | (uint32_t(b[1]) << 16) | (uint32_t(b[2]) << 8) | b[3];
}

// What a host driving the CLI gets: PNG on stdout, a light map, 16-bit PNGs with the DPI
// recorded, the version, and exact one-line messages for what it got wrong.
TEST(CliHosts, OutputsAndMessagesForHostsThatDriveIt) {
    TempDir dir;
    const std::string scene = kSceneDir + "/scene.svg";
    const std::string stdoutPng = dir / "stdout.png";
    DemoResult r = runDemo({"render", scene, "-o", "-", "--quality", "draft", "--scale", "0.1"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.compare(0, 8, "\x89PNG\r\n\x1a\n"), 0);
    EXPECT_EQ(bigEndian(pngChunk(r.out, "IHDR"), 0), 80u);  // 800 units at 0.1
    // 16-bit, 300 dpi recorded (11811 px/m), and the light map beside it.
    r = runDemo({"render", scene, "-o", dir / "d16.png", "--depth", "16", "--dpi", "300",
                 "--quality", "draft", "--light-map", dir / "map.png"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string png = readFile(dir / "d16.png"), map = readFile(dir / "map.png");
    EXPECT_EQ(pngChunk(png, "IHDR")[8], 16);  // bit depth
    const std::string phys = pngChunk(png, "pHYs");
    ASSERT_EQ(phys.size(), 9u);
    EXPECT_EQ(bigEndian(phys, 0), 11811u);
    EXPECT_EQ(phys[8], 1);  // metres
    EXPECT_EQ(bigEndian(pngChunk(map, "IHDR"), 0), 2500u);
    // The map is the light alone: ambient (0.25) in the blinds' shadow, 1 where lit.
    r = runDemo({"render", scene, "-o", dir / "lit.png", "--quality", "draft", "--scale", "0.2",
                 "--light-map", dir / "map.exr"});
    ASSERT_EQ(r.status, 0) << r.err;
    int w = 0, h = 0, tile = 0;
    const std::vector<float> m = readExr(dir / "map.exr", w, h, tile);
    ASSERT_EQ(w, 160);
    float lo = 1, hi = 0;
    for (float v : m) lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_NEAR(lo, 0.25f, 0.02f);
    EXPECT_NEAR(hi, 1.0f, 1e-6f);
    // On a raised object it is the light on its top (the book, 150..270 x 270..330: stripes of
    // the blinds), not the canvas's under it (ambient alone: the map would darken the book).
    float onBook = 0;
    const size_t channels = m.size() / (size_t(w) * h);
    for (int y = 56; y < 65; ++y)
        for (int x = 32; x < 52; ++x)
            onBook = std::max(onBook, m[(size_t(y) * w + x) * channels]);
    EXPECT_GT(onBook, 0.9f);
    r = runDemo({"--version"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out.rfind("dlls-demo ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("(ABI 1."), std::string::npos) << r.out;

    const std::string out = dir / "x.png";
    expectOneLineError(
        {"render", scene, "-o", dir / "nodir/sub/x.png"},
        "cannot write " + (dir / "nodir/sub/x.png") + ": no such folder " + (dir / "nodir/sub"));
    expectOneLineError({"render", scene, "-o", out, "--qualty", "final"},
                       "unknown option '--qualty' for render (did you mean '--quality'?)");
    expectOneLineError({"render", scene, "-o", dir / "x.tif"},
                       "-o must name a .png or .exr file (.tif and .tiff: with --tile), got '" +
                           (dir / "x.tif") + "'");
    expectOneLineError({"render", scene, "-o", out, "--region", "5000,5000,10,10"},
                       "--region 5000,5000,10,10 lies outside the canvas 0,0,800,500");
    expectOneLineError({"render", scene, "-o", out, "--samples", "0"},
                       "--samples must be at least 1 (leave it out for the quality's default)");
    expectOneLineError({"render", scene, "-o", out, "--depth", "12"},
                       "--depth must be 8 or 16, got '12'");
    expectOneLineError(
        {"render", scene, "-o", dir / "t.exr", "--tile", "64", "--light-map", dir / "m.png"},
        "--light-map is not written by a tiled render");
    expectOneLineError({"store", scene, "--print", "--alpha-s", "0.5"},
                       "--print takes no light options (they would be ignored)");
    expectOneLineError({"store", scene, "--print", "--remove"},
                       "--print and --remove are alternatives");
    std::ofstream(dir / "plain.svg")
        << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 4 3'/>";
    expectOneLineError(
        {"store", dir / "plain.svg", "--alpha-s", "0.5", "-o", dir / "nodir/x.svg"},
        "cannot write " + (dir / "nodir/x.svg") + ": no such folder " + (dir / "nodir"));
    EXPECT_FALSE(std::filesystem::exists(out));
}

// A stored light whose gel is embedded ("#id") renders with no gel file anywhere, and store
// keeps the reference as it is.
TEST(CliHosts, AStoredLightsEmbeddedGel) {
    TempDir dir;
    const std::string svg = dir / "embedded.svg";
    std::ofstream(svg)
        << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'><metadata "
           "id=\"dlls-light\"><dlls:light xmlns:dlls=\"urn:dlls:light:1\">{\"format\":"
           "\"dlls.light\",\"version\":1,\"gel\":\"#g\",\"texture_rect\":[0,0,40,30],"
           "\"alpha_s\":1}</dlls:light></metadata><defs><image id='g' width='1' height='1' "
           "href=\"data:image/svg+xml,%3Csvg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 1 1'"
           "%3E%3Crect width='1' height='1' fill='%23ff0000'/%3E%3C/svg%3E\"/></defs>"
           "<rect width='40' height='30' fill='#fff'/></svg>";
    DemoResult r = runDemo(
        {"render", svg, "-o", dir / "e.png", "--irradiance", dir / "e.exr", "--quality", "draft"});
    ASSERT_EQ(r.status, 0) << r.err;
    int w = 0, h = 0, tile = 0;
    const std::vector<float> e = readExr(dir / "e.exr", w, h, tile);
    ASSERT_EQ(w, 40);
    EXPECT_NEAR(e[(15 * 40 + 20) * 3], 1.0f, 0.01f);
    EXPECT_NEAR(e[(15 * 40 + 20) * 3 + 1], 0.0f, 0.01f);
    ASSERT_EQ(runDemo({"store", svg, "--alpha-s", "0.9"}).status, 0);
    EXPECT_EQ(json::parse(runDemo({"store", svg, "--print"}).out)["gel"], "#g");
}

}  // namespace

namespace {

// Several lights: store adds, lists, selects, changes and removes them; render sums them, each
// tinted by its colour, under the set's ambient.
TEST(CliLights, StoreAddsListsAndRemovesLightsAndRenderSumsThem) {
    TempDir dir;
    const std::string svg = dir / "scene.svg";
    std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>\n"
                          "<rect width='40' height='30' fill='#fff'/></svg>";
    auto irradiance = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = {"render",       svg,           "-o",        dir / "e.png",
                                         "--irradiance", dir / "e.exr", "--quality", "draft"};
        args.insert(args.end(), extra.begin(), extra.end());
        const DemoResult r = runDemo(args);
        EXPECT_EQ(r.status, 0) << r.err;
        int w = 0, h = 0, tile = 0;
        return readExr(dir / "e.exr", w, h, tile);
    };
    ASSERT_EQ(runDemo({"store", svg, "--rect", "0,0,20,30", "--name", "left"}).status, 0);
    DemoResult r = runDemo({"store", svg, "--add", "--name", "right", "--rect", "20,0,20,30",
                            "--color", "0.25,0.5,1", "--intensity", "2"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = runDemo({"store", svg, "--list"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("1 left color 1,1,1 rect 0,0,20,30"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2 right color 0.25,0.5,1 rect 20,0,20,30"), std::string::npos) << r.out;
    EXPECT_NE(json::parse(runDemo({"store", svg, "--print"}).out)["format"], "dlls.light");

    std::vector<float> e = irradiance({});
    const size_t left = size_t(15 * 40 + 5) * 3, right = size_t(15 * 40 + 35) * 3;
    EXPECT_NEAR(e[left], 1.0f, 0.01f);
    EXPECT_NEAR(e[left + 2], 1.0f, 0.01f);
    EXPECT_NEAR(e[right], 0.5f, 0.01f);  // 2 x 0.25
    EXPECT_NEAR(e[right + 1], 1.0f, 0.01f);
    EXPECT_NEAR(e[right + 2], 2.0f, 0.02f);

    // --select changes one light for a render (by name or index), leaving the file alone.
    const std::string before = readFile(svg);
    e = irradiance({"--select", "right", "--intensity", "4"});
    EXPECT_NEAR(e[right + 2], 4.0f, 0.04f);
    EXPECT_NEAR(e[left], 1.0f, 0.01f);
    // The right light's gel turned by a quarter about (30, 15): it now spans x 15..45, y 5..25.
    e = irradiance({"--select", "right", "--gel-rotation", "90"});
    EXPECT_NEAR(e[size_t(15 * 40 + 17) * 3 + 2], 3.0f, 0.03f);  // the left light's 1 + 2
    EXPECT_NEAR(e[size_t(2 * 40 + 35) * 3 + 2], 0.0f, 1e-6f);   // above the turned gel
    e = irradiance({"--select", "1", "--color", "0,1,0"});
    EXPECT_NEAR(e[left], 0.0f, 1e-6f);
    EXPECT_NEAR(e[left + 1], 1.0f, 0.01f);
    EXPECT_EQ(readFile(svg), before);
    // A coloured ambient for the set.
    ASSERT_EQ(runDemo({"store", svg, "--ambient", "0.1,0.2,0.3"}).status, 0);
    EXPECT_NE(runDemo({"store", svg, "--list"}).out.find("ambient 0.1,0.2,0.3"), std::string::npos);
    // Storing what is stored leaves every byte.
    const std::string stored = readFile(svg);
    ASSERT_EQ(runDemo({"store", svg}).status, 0);
    EXPECT_EQ(readFile(svg), stored);

    expectOneLineError({"render", svg, "-o", dir / "x.png", "--select", "3"},
                       "--select 3: the scene has 2 light(s)");
    expectOneLineError({"store", svg, "--add", "--name", "left"},
                       "--name left: another light of the scene has that name");
    expectOneLineError({"store", svg, "--remove-light", "nope"}, "--remove-light nope");
    expectOneLineError({"store", svg, "--add", "--list"}, "--list and --add are alternatives");
    expectOneLineError({"render", svg, "-o", dir / "x.png", "--color", "1,1"}, "--color");
    EXPECT_EQ(readFile(svg), stored);

    ASSERT_EQ(runDemo({"store", svg, "--remove-light", "left"}).status, 0);
    r = runDemo({"store", svg, "--list"});
    EXPECT_EQ(r.out.find("left"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 right"), std::string::npos) << r.out;

    // --light repeats: each file one light or a set, their lights in order.
    std::ofstream(dir / "a.json")
        << R"({"format":"dlls.light","version":1,"texture_rect":[0,0,40,30],"ambient":0})";
    std::ofstream(dir / "b.json")
        << R"({"format":"dlls.lights","version":1,"ambient":[0.5,0.5,0.5],)"
        << R"("lights":[{"color":[0,0,1],"texture_rect":[0,0,40,30]}]})";
    e = irradiance({"--light", dir / "a.json", "--light", dir / "b.json"});
    EXPECT_NEAR(e[left], 1.0f, 0.01f);
    EXPECT_NEAR(e[left + 2], 2.0f, 0.02f);
}

// The light options' domains and defaults come from the plugin's description of the light
// (dlls.light_fields/1), not from a copy in the demo.
// As rsvg-convert and resvg take them: the scene on standard input, a size in pixels.
TEST(CliRender, ReadsTheSceneFromStandardInputAndTakesASizeInPixels) {
    TempDir dir;
    const std::string scene = kSceneDir + "/scene.svg";
    const std::vector<std::string> common{"--quality", "draft", "--base-dir", kSceneDir};
    auto render = [&](const std::string &input, const std::string &out,
                      std::vector<std::string> size, const std::string &stdinFile = "/dev/null") {
        std::vector<std::string> args{"render", input, "-o", out};
        args.insert(args.end(), common.begin(), common.end());
        args.insert(args.end(), size.begin(), size.end());
        return runDemo(args, stdinFile);
    };
    ASSERT_EQ(render(scene, dir / "file.png", {"--scale", "0.25"}).status, 0);
    const DemoResult piped = render("-", dir / "piped.png", {"--scale", "0.25"}, scene);
    ASSERT_EQ(piped.status, 0) << piped.err;
    EXPECT_EQ(readFile(dir / "piped.png"), readFile(dir / "file.png"));

    const auto [w, h] = imageSize(dir / "file.png");
    ASSERT_GT(w, 0u);
    ASSERT_EQ(render(scene, dir / "w.png", {"--width", std::to_string(2 * w)}).status, 0);
    EXPECT_EQ(imageSize(dir / "w.png"), std::make_pair(2 * w, 2 * h));
    ASSERT_EQ(render(scene, dir / "h.png", {"--height", std::to_string(h)}).status, 0);
    EXPECT_EQ(readFile(dir / "h.png"), readFile(dir / "file.png"));  // the same scale: 0.25
    // Both: the largest size within them, the aspect kept.
    ASSERT_EQ(render(scene, dir / "wh.png",
                     {"--width", std::to_string(4 * w), "--height", std::to_string(h)})
                  .status,
              0);
    EXPECT_EQ(imageSize(dir / "wh.png"), std::make_pair(w, h));

    expectOneLineError({"render", scene, "-o", dir / "x.png", "--width", "100", "--scale", "2"},
                       "alternatives");
    expectOneLineError({"render", scene, "-o", dir / "x.png", "--height", "0"},
                       "at least 1 pixel");
    expectOneLineError({"render", scene, "-o", dir / "x.png", "--width", "12.5"}, "--width");
    expectOneLineError({"render", "-", "-o", dir / "x.png", "--light", "-"},
                       "cannot both read standard input");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

// Written files get the mode any program writing them would give: a new one 0666 under the
// umask (not mkstemp's 0600), a replaced one its own.
TEST(CliRender, OutputsHonourTheUmaskAndKeepAReplacedFilesMode) {
    TempDir dir;
    namespace fs = std::filesystem;
    auto mode = [](const std::string &path) {
        return fs::status(path).permissions() & fs::perms::mask;
    };
    const mode_t before = ::umask(027);
    const DemoResult r = runDemo({"render", kSceneDir + "/scene.svg", "-o", dir / "out.png",
                                  "--quality", "draft", "--scale", "0.1"});
    ::umask(022);
    const DemoResult again = runDemo({"render", kSceneDir + "/scene.svg", "-o", dir / "new.png",
                                      "--quality", "draft", "--scale", "0.1"});
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(mode(dir / "out.png"), fs::perms(0640));
    EXPECT_EQ(mode(dir / "new.png"), fs::perms(0644));
    fs::permissions(dir / "new.png", fs::perms(0604));
    ASSERT_EQ(runDemo({"render", kSceneDir + "/scene.svg", "-o", dir / "new.png", "--quality",
                       "draft", "--scale", "0.1"})
                  .status,
              0);
    EXPECT_EQ(mode(dir / "new.png"), fs::perms(0604));
    // The store command's SVG too.
    fs::copy_file(kSceneDir + "/scene.svg", dir / "scene.svg");
    fs::copy_file(kSceneDir + "/blinds.svg", dir / "blinds.svg");  // (its stored gel)
    fs::permissions(dir / "scene.svg", fs::perms(0664));
    const DemoResult stored = runDemo({"store", dir / "scene.svg", "--alpha-s", "0.6"});
    ASSERT_EQ(stored.status, 0) << stored.err;
    EXPECT_EQ(mode(dir / "scene.svg"), fs::perms(0664));
    ::umask(before);
}

TEST(CliHelp, OptionsShowWhatTheyTakeAndAMistypedCommandIsNamed) {
    const DemoResult r = runDemo({"render", "--help"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char *shown : {"--scale NUMBER", "--width INT", "--region X,Y,W,H",
                              "--shadow-dir DX,DY", "--quality draft|preview|final|reference",
                              "-o,--output FILE", "--blur KA,KB[,DEG]"})
        EXPECT_NE(r.out.find(shown), std::string::npos) << shown;
    EXPECT_EQ(r.out.find(" TEXT"), std::string::npos) << r.out;
    expectOneLineError({"rendr", "x.svg"}, "unknown command 'rendr' (did you mean 'render'?)");
    expectOneLineError({"paint", "x.svg"}, "expected: render, store, edit or light");
}

TEST(CliHelp, LightOptionsShowThePluginsDomainsAndDefaults) {
    const DemoResult r = runDemo({"render", "--help"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto line = [&](const std::string &option) {
        const size_t at = r.out.find(std::string("  ").append(option).append(" "));
        EXPECT_NE(at, std::string::npos) << option;
        return at == std::string::npos ? std::string()
                                       : r.out.substr(at, r.out.find('\n', at) - at);
    };
    EXPECT_NE(line("--alpha-s").find("(0, 1], at least 1e-09 (default 0.8)"), std::string::npos)
        << line("--alpha-s");
    EXPECT_NE(line("--alpha-e").find("[0, 1) (default 0)"), std::string::npos);
    EXPECT_NE(line("--intensity").find("(0, 1e+30] (default 1)"), std::string::npos);
    EXPECT_NE(line("--normalize").find("exact|paper (default exact)"), std::string::npos);
    EXPECT_NE(line("--gel-height").find("0 (automatic) or [1e-12, 1e+12] (canvas units)"),
              std::string::npos);
    EXPECT_NE(line("--blur").find("blur_a, blur_b: [0, 1e+12] (canvas units)"), std::string::npos);
    EXPECT_NE(line("--gel-rotation").find("|v| <= 1e+06 (degrees) (default 0)"), std::string::npos);
    // The demo's own default for the rectangle (the canvas) is not replaced by the plugin's.
    EXPECT_EQ(line("--rect").find("(default 0,0,100,100)"), std::string::npos);

    // Without a plugin the help still prints, without the domains.
    const DemoResult bare = runDemo({"--plugin", "/nonexistent/libdlls.so", "render", "--help"});
    EXPECT_EQ(bare.status, 0);
    EXPECT_NE(bare.out.find("--alpha-s"), std::string::npos);
    EXPECT_EQ(bare.out.find("at least 1e-09"), std::string::npos);
}

}  // namespace
