// `dlls-demo edit` driven for real: an X server (Xvfb), pointer and keys from xdotool,
// screenshots of the server's root window (ImageMagick import). Drags the shadow handle and
// the blur handle, saves, and checks the light stored in the SVG and the pixels where the
// shadow moved.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string quote(const std::string &s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// A child process with its stdout on a pipe.
struct Child {
    pid_t pid = -1;
    int out = -1;
    std::string buffer;

    void start(const std::vector<std::string> &argv, const std::string &display) {
        int fds[2];
        ASSERT_EQ(pipe(fds), 0);
        pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            dup2(fds[1], 1);
            close(fds[0]);
            setenv("DISPLAY", display.c_str(), 1);
            std::vector<char *> args;
            for (const std::string &a : argv) args.push_back(const_cast<char *>(a.c_str()));
            args.push_back(nullptr);
            execv(args[0], args.data());
            _exit(127);
        }
        close(fds[1]);
        out = fds[0];
    }
    // The next stdout line, or "" after timeoutMs.
    std::string line(int timeoutMs) {
        const auto deadline =
            std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
        while (true) {
            const size_t nl = buffer.find('\n');
            if (nl != std::string::npos) {
                std::string l = buffer.substr(0, nl);
                buffer.erase(0, nl + 1);
                return l;
            }
            const int left = int(std::chrono::duration_cast<std::chrono::milliseconds>(
                                     deadline - std::chrono::steady_clock::now())
                                     .count());
            if (left <= 0 || out < 0) return "";
            pollfd p{out, POLLIN, 0};
            if (poll(&p, 1, left) <= 0) return "";
            char chunk[4096];
            const ssize_t n = read(out, chunk, sizeof chunk);
            if (n <= 0) return "";
            buffer.append(chunk, size_t(n));
        }
    }
    // Lines until one with event `event` (and converged, for frames); null on timeout.
    json waitFor(const std::string &event, bool converged, int timeoutMs = 60000) {
        const auto deadline =
            std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
        while (std::chrono::steady_clock::now() < deadline) {
            const std::string l = line(1000);
            if (l.empty()) continue;
            const json j = json::parse(l, nullptr, false);
            if (j.is_discarded()) continue;
            if (j["event"] == event && (!converged || j["converged"] == true)) return j;
        }
        return nullptr;
    }
    // The next "drawn" event (what the window shows) with the overlay as asked, of a
    // converged image; null on timeout.
    json waitForDrawn(bool overlay, int timeoutMs = 60000) {
        const auto deadline =
            std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
        while (std::chrono::steady_clock::now() < deadline) {
            const json j = waitFor("drawn", true, 1000);
            if (!j.is_null() && j["overlay"] == overlay) return j;
        }
        return nullptr;
    }
    void stop() {
        if (pid > 0) {
            kill(pid, SIGTERM);
            waitpid(pid, nullptr, 0);
            pid = -1;
        }
        if (out >= 0) close(out);
        out = -1;
    }
    ~Child() { stop(); }
};

// What `dlls-demo store SCENE --list` prints: one line per stored light.
std::string storedLights(const std::string &scene) {
    FILE *p = popen((quote(DLLS_DEMO_PATH) + " store " + quote(scene) + " --list").c_str(), "r");
    std::string text;
    if (!p) return text;
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, p)) text.append(buf, n);
    pclose(p);
    return text;
}

bool onPath(const std::string &tool) {
    return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

struct Shot {
    int w = 0, h = 0;
    std::vector<float> rgb;
    // Mean luminance over a screen rectangle.
    double mean(double x0, double y0, double x1, double y1) const {
        double sum = 0;
        int n = 0;
        for (int y = int(y0); y < int(y1); ++y)
            for (int x = int(x0); x < int(x1); ++x) {
                if (x < 0 || y < 0 || x >= w || y >= h) continue;
                const float *p = &rgb[(size_t(y) * w + x) * 3];
                sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
                ++n;
            }
        return n ? sum / n : -1;
    }
};

class EditorUnderXvfb : public ::testing::Test {
  protected:
    void SetUp() override {
        for (const char *tool : {"Xvfb", "xdotool", "import"})
            ASSERT_TRUE(onPath(tool)) << tool << " is needed (.ci/install-deps installs it)";
        dir_ = fs::temp_directory_path() / ("dlls-editor-" + std::to_string(getpid()));
        fs::create_directories(dir_);
        display_ = std::string(":").append(std::to_string(70 + getpid() % 200));
        xvfb_.start({"/usr/bin/Xvfb", display_, "-screen", "0", "800x600x24", "-nolisten", "tcp"},
                    display_);
        // Wait until the server answers.
        bool up = false;
        for (int i = 0; i < 100 && !up; ++i) {
            up = x("getdisplaygeometry >/dev/null 2>&1");
            if (!up) std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        ASSERT_TRUE(up) << "Xvfb did not start on " << display_;
    }
    void TearDown() override {
        editor_.stop();
        xvfb_.stop();
        fs::remove_all(dir_);
    }
    bool x(const std::string &args) const {
        return std::system(("DISPLAY=" + display_ + " xdotool " + args).c_str()) == 0;
    }
    Shot screenshot(const std::string &name) const {
        const std::string path = (dir_ / name).string();
        EXPECT_EQ(
            std::system(("DISPLAY=" + display_ + " import -window root " + quote(path)).c_str()),
            0);
        Shot s;
        auto in = OIIO::ImageInput::open(path);
        if (!in) return s;
        s.w = in->spec().width;
        s.h = in->spec().height;
        s.rgb.resize(size_t(s.w) * s.h * 3);
        in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, s.rgb.data());
        return s;
    }
    // The editor's X window id ("" when it has none).
    std::string editorWindow() const {
        FILE *p = popen(
            ("DISPLAY=" + display_ + " xdotool search --sync --name 'dlls-demo edit'").c_str(),
            "r");
        if (!p) return "";
        char id[64] = {0};
        const bool read = fgets(id, sizeof id, p) != nullptr;
        pclose(p);
        return read ? std::to_string(std::stoul(id)) : "";
    }
    // Press at a, move in steps to b, release (window-relative pixels).
    void dragOnWindow(const std::string &window, double ax, double ay, double bx, double by) {
        auto at = [&](double px, double py) {
            return "mousemove --window " + window + " " + std::to_string(int(std::lround(px))) +
                   " " + std::to_string(int(std::lround(py)));
        };
        ASSERT_TRUE(x(at(ax, ay)));
        ASSERT_TRUE(x("mousedown 1"));
        for (int k = 1; k <= 8; ++k)
            ASSERT_TRUE(x(at(ax + (bx - ax) * k / 8, ay + (by - ay) * k / 8)));
        ASSERT_TRUE(x("mouseup 1"));
    }

    // A box of height 40 in the middle of a 400 x 300 canvas, under the light `dlls-demo store`
    // makes of storeArgs; its path.
    std::string boxScene(const std::string &storeArgs) const {
        const std::string scene = (dir_ / "scene.svg").string();
        std::ofstream(scene) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 400 300'>"
                                "<rect width='400' height='300' fill='#e8e8e8'/>"
                                "<rect id='box' x='150' y='110' width='60' height='60' fill='#335'"
                                " data-height='40'/></svg>";
        EXPECT_EQ(std::system(
                      (quote(DLLS_DEMO_PATH) + " store " + quote(scene) + " " + storeArgs).c_str()),
                  0);
        return scene;
    }

    fs::path dir_;
    std::string display_;
    Child xvfb_, editor_;
};

TEST_F(EditorUnderXvfb, DragShadowAndBlurThenSaveStoresTheLightAndMovesTheShadow) {
    // A box of height 40 in the middle; shadows fall to the right (+x) to begin with.
    const std::string demo = DLLS_DEMO_PATH;
    const std::string scene = boxScene("--shadow-dir 1,0 --alpha-s 0.7 --blur 2,2 --ambient 0.2");
    editor_.start({demo, "edit", scene, "--trace", "--size", "640x480"}, display_);
    json frame = editor_.waitFor("frame", true);
    ASSERT_FALSE(frame.is_null()) << "the editor showed no converged frame";
    const std::string window = editorWindow();
    ASSERT_FALSE(window.empty());
    ASSERT_TRUE(x("windowmove " + window + " 0 0"));
    // Keys go to the focused window as real (XTEST) events: GTK ignores sent ones.
    ASSERT_TRUE(x("windowfocus --sync " + window));
    // The view maps canvas to window pixels: screen = (canvas - origin) * zoom.
    const double zoom = frame["view"][0], ox = frame["view"][1], oy = frame["view"][2];
    auto sx = [&](double cx) { return (cx - ox) * zoom; };
    auto sy = [&](double cy) { return (cy - oy) * zoom; };

    // Screenshots once the window has drawn the state they show (the editor reports each
    // draw), so a slow machine or a sanitizer build waits longer rather than shooting early.
    ASSERT_TRUE(x("key o"));  // overlay off for the screenshot
    ASSERT_FALSE(editor_.waitForDrawn(false).is_null());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the X server's copy
    const Shot before = screenshot("before.png");
    ASSERT_TRUE(x("key o"));
    ASSERT_FALSE(editor_.waitForDrawn(true).is_null());

    // Drag the shadow handle from the right of the centre to below it (same length).
    const json shadow = frame["handles"]["shadow"];
    const double cx = sx(200), cy = sy(150);  // the texture centre: the rect is the canvas
    const double hx = shadow[0], hy = shadow[1];
    const double length = std::hypot(hx - cx, hy - cy);
    dragOnWindow(window, hx, hy, cx, cy + length);
    ASSERT_FALSE(editor_.waitFor("drag-end", false, 10000).is_null());
    frame = editor_.waitFor("frame", true);
    ASSERT_FALSE(frame.is_null());
    // Drag the blur a handle 30 px further out along its axis.
    const double bx = frame["handles"]["blur_a"][0], by = frame["handles"]["blur_a"][1];
    const double ux = (bx - cx) / std::hypot(bx - cx, by - cy),
                 uy = (by - cy) / std::hypot(bx - cx, by - cy);
    dragOnWindow(window, bx, by, bx + 30 * ux, by + 30 * uy);
    ASSERT_FALSE(editor_.waitFor("drag-end", false, 10000).is_null());
    ASSERT_FALSE(editor_.waitFor("frame", true).is_null());
    ASSERT_TRUE(x("key ctrl+s"));
    ASSERT_FALSE(editor_.waitFor("saved", false, 10000).is_null());
    // Ctrl+E exports the lit design (the canvas at one pixel per unit) as PNG.
    ASSERT_TRUE(x("key ctrl+e"));
    const json exported = editor_.waitFor("exported", false, 30000);
    ASSERT_FALSE(exported.is_null());
    {
        auto png = OIIO::ImageInput::open(exported["path"].get<std::string>());
        ASSERT_TRUE(png);
        EXPECT_EQ(png->spec().width, 400);
        EXPECT_EQ(png->spec().height, 300);
    }
    ASSERT_TRUE(x("key o"));
    ASSERT_FALSE(editor_.waitForDrawn(false).is_null());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the X server's copy
    const Shot after = screenshot("after.png");

    // The stored light changed as dragged: shadows now fall down (+y) with the same length,
    // the blur grew by 30 px / zoom.
    FILE *p = popen((quote(demo) + " store " + quote(scene) + " --print").c_str(), "r");
    ASSERT_TRUE(p);
    std::string text;
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, p)) text.append(buf, n);
    pclose(p);
    const json light = json::parse(text);
    const double dx = light["shadow_dir"][0], dy = light["shadow_dir"][1];
    EXPECT_NEAR(std::atan2(dy, dx) * 180 / M_PI, 90, 3);
    EXPECT_NEAR(double(light["alpha_s"]), 0.7, 0.03);
    EXPECT_NEAR(double(light["blur"][0]), 2 + 30 / zoom, 1.5);
    EXPECT_EQ(double(light["blur"][1]), 2);

    // The screenshots differ where the shadow moved: right of the box it was dark and is lit,
    // below the box it was lit and is dark. Elsewhere (the top-left corner) nothing changed.
    ASSERT_EQ(before.w, after.w);
    const double rightBefore = before.mean(sx(214), sy(120), sx(240), sy(160));
    const double rightAfter = after.mean(sx(214), sy(120), sx(240), sy(160));
    const double belowBefore = before.mean(sx(160), sy(174), sx(200), sy(200));
    const double belowAfter = after.mean(sx(160), sy(174), sx(200), sy(200));
    EXPECT_GT(rightAfter, rightBefore + 0.2) << rightBefore << " -> " << rightAfter;
    EXPECT_LT(belowAfter, belowBefore - 0.2) << belowBefore << " -> " << belowAfter;
    EXPECT_NEAR(after.mean(sx(10), sy(10), sx(60), sy(60)),
                before.mean(sx(10), sy(10), sx(60), sy(60)), 0.01);
}

// Several lights: N adds one (selected, named), its handles drag it and not the first,
// Tab selects the other, Delete removes it, Ctrl+S stores them all.
TEST_F(EditorUnderXvfb, AddSelectDragAndRemoveLightsThenSaveStoresThemAll) {
    const std::string demo = DLLS_DEMO_PATH;
    const std::string scene = boxScene("--shadow-dir 1,0 --alpha-s 0.7 --name key");
    editor_.start({demo, "edit", scene, "--trace", "--size", "640x480"}, display_);
    json frame = editor_.waitFor("frame", true);
    ASSERT_FALSE(frame.is_null());
    EXPECT_EQ(frame["lights"], 1);
    const std::string window = editorWindow();
    ASSERT_FALSE(window.empty());
    ASSERT_TRUE(x("windowmove " + window + " 0 0"));
    ASSERT_TRUE(x("windowfocus --sync " + window));
    const json keyShadow = frame["handles"]["shadow"];

    ASSERT_TRUE(x("key n"));
    json lights = editor_.waitFor("lights", false, 10000);
    ASSERT_FALSE(lights.is_null());
    EXPECT_EQ(lights["lights"], 2);
    EXPECT_EQ(lights["selected"], 1);
    frame = editor_.waitFor("frame", true);
    ASSERT_FALSE(frame.is_null());
    // The new light (defaults: shadows toward +x+y) has its own shadow handle: drag it up.
    const double hx = frame["handles"]["shadow"][0], hy = frame["handles"]["shadow"][1];
    dragOnWindow(window, hx, hy, hx, hy - 60);
    ASSERT_FALSE(editor_.waitFor("drag-end", false, 10000).is_null());
    frame = editor_.waitFor("frame", true);
    ASSERT_FALSE(frame.is_null());
    ASSERT_TRUE(x("key Tab"));
    lights = editor_.waitFor("lights", false, 10000);
    ASSERT_FALSE(lights.is_null());
    EXPECT_EQ(lights["selected"], 0);
    // The first light's handle did not move.
    EXPECT_NEAR(double(lights["handles"]["shadow"][0]), double(keyShadow[0]), 0.5);
    EXPECT_NEAR(double(lights["handles"]["shadow"][1]), double(keyShadow[1]), 0.5);
    ASSERT_TRUE(x("key ctrl+s"));
    ASSERT_FALSE(editor_.waitFor("saved", false, 10000).is_null());

    std::string text = storedLights(scene);
    EXPECT_NE(text.find("1 key "), std::string::npos) << text;
    EXPECT_NE(text.find("shadow-dir 1,0 "), std::string::npos) << text;
    EXPECT_NE(text.find("2 light-2 "), std::string::npos) << text;
    EXPECT_EQ(text.find("shadow-dir 1,1 "), std::string::npos) << text;  // light-2 was dragged

    ASSERT_TRUE(x("key Delete"));  // the selected (first) light
    lights = editor_.waitFor("lights", false, 10000);
    ASSERT_FALSE(lights.is_null());
    EXPECT_EQ(lights["lights"], 1);
    ASSERT_TRUE(x("key ctrl+s"));
    ASSERT_FALSE(editor_.waitFor("saved", false, 10000).is_null());
    text = storedLights(scene);
    EXPECT_EQ(text.find(" key "), std::string::npos) << text;
    EXPECT_NE(text.find("1 light-2 "), std::string::npos) << text;
}

// The rotation handle turns the gel about the rectangle's centre; Shift snaps to 15 degrees.
TEST_F(EditorUnderXvfb, TheRotationHandleTurnsTheGelAndSaveStoresIt) {
    const std::string scene = (dir_ / "scene.svg").string();
    std::ofstream(scene) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 400 300'>"
                            "<rect width='400' height='300' fill='#e8e8e8'/></svg>";
    const std::string demo = DLLS_DEMO_PATH;
    ASSERT_EQ(
        std::system((quote(demo) + " store " + quote(scene) + " --rect 100,75,200,150").c_str()),
        0);
    editor_.start({demo, "edit", scene, "--trace", "--size", "640x480"}, display_);
    json frame = editor_.waitFor("frame", true);
    ASSERT_FALSE(frame.is_null());
    EXPECT_EQ(double(frame["gel_rotation"]), 0);
    const std::string window = editorWindow();
    ASSERT_FALSE(window.empty());
    ASSERT_TRUE(x("windowmove " + window + " 0 0"));
    ASSERT_TRUE(x("windowfocus --sync " + window));
    const double zoom = frame["view"][0], ox = frame["view"][1], oy = frame["view"][2];
    const double cx = (200 - ox) * zoom, cy = (150 - oy) * zoom;  // the rectangle's centre
    const double kx = frame["handles"]["rotate"][0], ky = frame["handles"]["rotate"][1];
    EXPECT_NEAR(kx, cx, 0.5);  // straight above the centre
    const double reach = std::hypot(kx - cx, ky - cy);
    // To the right of the centre, a little off: a quarter turn with Shift's 15-degree steps.
    ASSERT_TRUE(x("keydown shift"));
    dragOnWindow(window, kx, ky, cx + reach, cy + 9);
    ASSERT_TRUE(x("keyup shift"));
    ASSERT_FALSE(editor_.waitFor("drag-end", false, 10000).is_null());
    frame = editor_.waitFor("frame", true);
    ASSERT_FALSE(frame.is_null());
    EXPECT_EQ(double(frame["gel_rotation"]), 90);
    ASSERT_TRUE(x("key ctrl+s"));
    ASSERT_FALSE(editor_.waitFor("saved", false, 10000).is_null());
    const std::string text = storedLights(scene);
    EXPECT_NE(text.find("gel-rotation 90 "), std::string::npos) << text;
    EXPECT_NE(text.find("rect 100,75,200,150 "), std::string::npos) << text;
}

// P opens the selected light's properties: its name and colour (sRGB hex, stored linear); a
// name another light has is refused in the dialog.
TEST_F(EditorUnderXvfb, ThePropertiesDialogNamesAndColoursALight) {
    const std::string scene = (dir_ / "scene.svg").string();
    std::ofstream(scene) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 400 300'>"
                            "<rect width='400' height='300' fill='#e8e8e8'/></svg>";
    const std::string demo = DLLS_DEMO_PATH;
    ASSERT_EQ(std::system((quote(demo) + " store " + quote(scene) + " --name key").c_str()), 0);
    editor_.start({demo, "edit", scene, "--trace", "--size", "640x480"}, display_);
    ASSERT_FALSE(editor_.waitFor("frame", true).is_null());
    const std::string window = editorWindow();
    ASSERT_FALSE(window.empty());
    ASSERT_TRUE(x("windowfocus --sync " + window));
    // Into the dialog's fields: the name, then (Tab) the colour.
    const auto fill = [&](const std::string &name, const std::string &hex) {
        ASSERT_FALSE(editor_.waitFor("properties", false, 10000).is_null());
        ASSERT_TRUE(x("search --sync --name 'Light properties' windowfocus --sync"));
        ASSERT_TRUE(x("key ctrl+a"));
        ASSERT_TRUE(x("type " + quote(name)));
        if (!hex.empty()) {
            ASSERT_TRUE(x("key Tab ctrl+a"));
            ASSERT_TRUE(x("type " + quote(hex)));
        }
        ASSERT_TRUE(x("key Return"));
    };
    ASSERT_TRUE(x("key p"));
    fill("warm", "#ff8040");
    json lights = editor_.waitFor("lights", false, 10000);
    ASSERT_FALSE(lights.is_null());
    EXPECT_EQ(lights["name"], "warm");
    // #ff8040 decoded from sRGB: 1, ((0x80/255 + 0.055)/1.055)^2.4, ((0x40/255 + 0.055)/1.055)^2.4.
    EXPECT_DOUBLE_EQ(double(lights["color"][0]), 1.0);
    EXPECT_NEAR(double(lights["color"][1]), 0.2158605, 1e-6);
    EXPECT_NEAR(double(lights["color"][2]), 0.0512694, 1e-6);

    ASSERT_TRUE(x("windowfocus --sync " + window));
    ASSERT_TRUE(x("key n"));
    ASSERT_FALSE(editor_.waitFor("lights", false, 10000).is_null());
    ASSERT_TRUE(x("key p"));
    fill("warm", "");  // refused: the first light has it; the dialog stays open
    ASSERT_TRUE(x("key ctrl+a"));
    ASSERT_TRUE(x("type fill"));
    ASSERT_TRUE(x("key Return"));
    lights = editor_.waitFor("lights", false, 10000);
    ASSERT_FALSE(lights.is_null());
    EXPECT_EQ(lights["selected"], 1);
    EXPECT_EQ(lights["name"], "fill");
    EXPECT_EQ(lights["color"], json::array({1.0, 1.0, 1.0}));  // untouched: exactly as it was

    ASSERT_TRUE(x("windowfocus --sync " + window));
    ASSERT_TRUE(x("key ctrl+s"));
    ASSERT_FALSE(editor_.waitFor("saved", false, 10000).is_null());
    const std::string text = storedLights(scene);
    EXPECT_NE(text.find("1 warm color 1,0.215861,0.0512695 "), std::string::npos) << text;
    EXPECT_NE(text.find("2 fill color 1,1,1 "), std::string::npos) << text;
}

}  // namespace

namespace {

// H over a raised object cycles its top's profile and the shadow follows; J varies it; Ctrl+S
// writes data-profile into the document, which then loads with that profile.
TEST_F(EditorUnderXvfb, HCyclesAnObjectsProfileAndSaveWritesIt) {
    const std::string demo = DLLS_DEMO_PATH;
    const std::string scene = boxScene("--shadow-dir 1,0 --alpha-s 0.7 --ambient 0.2");
    editor_.start({demo, "edit", scene, "--trace", "--size", "640x480"}, display_);
    json frame = editor_.waitFor("frame", true);
    ASSERT_FALSE(frame.is_null());
    const std::string window = editorWindow();
    ASSERT_FALSE(window.empty());
    ASSERT_TRUE(x("windowmove " + window + " 0 0"));
    ASSERT_TRUE(x("windowfocus --sync " + window));
    const double zoom = frame["view"][0], ox = frame["view"][1], oy = frame["view"][2];
    auto sx = [&](double cx) { return (cx - ox) * zoom; };
    auto sy = [&](double cy) { return (cy - oy) * zoom; };
    auto shadowRight = [&](const std::string &name) {  // the canvas right of the box
        EXPECT_TRUE(x("key o"));
        EXPECT_FALSE(editor_.waitForDrawn(false).is_null());
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const double m = screenshot(name).mean(sx(222), sy(125), sx(236), sy(155));
        EXPECT_TRUE(x("key o"));
        EXPECT_FALSE(editor_.waitForDrawn(true).is_null());
        return m;
    };
    const double flat = shadowRight("flat.png");
    // Over the box: H four times, flat -> bevel -> round -> dome -> plane.
    ASSERT_TRUE(x("mousemove --window " + window + " " + std::to_string(int(sx(180))) + " " +
                  std::to_string(int(sy(140)))));
    const char *expected[] = {"bevel 10", "round 10", "dome", "plane 1.333 0"};
    for (const char *profile : expected) {
        ASSERT_TRUE(x("key h"));
        const json j = editor_.waitFor("profile", false, 10000);
        ASSERT_FALSE(j.is_null());
        EXPECT_EQ(j["object"], "box");
        EXPECT_EQ(j["profile"], profile);
    }
    ASSERT_TRUE(x("key h"));  // back to flat, then a dome
    ASSERT_FALSE(editor_.waitFor("profile", false, 10000).is_null());
    for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(x("key h"));
        ASSERT_FALSE(editor_.waitFor("profile", false, 10000).is_null());
    }
    ASSERT_FALSE(editor_.waitFor("frame", true).is_null());
    // A dome of height 40 over a 60-wide box: its crown's shadow ends 40 tan(theta) past
    // the centre, and it no longer fills the flat block's shadow beside the box.
    const double dome = shadowRight("dome.png");
    EXPECT_GT(dome, flat + 0.1) << flat << " -> " << dome;
    ASSERT_TRUE(x("key ctrl+s"));
    ASSERT_FALSE(editor_.waitFor("saved", false, 10000).is_null());
    std::ifstream in(scene);
    const std::string saved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(saved.find("data-profile=\"dome\""), std::string::npos) << saved;
    EXPECT_NE(saved.find("\"alpha_s\":0.7"), std::string::npos);  // the light kept
}

}  // namespace
