#include "editor/editor.h"
#include "editor/profile_editor.h"

#include <dlls/cairo/dlls_overlay_cairo.h>
#include <gtk/gtk.h>
#include <dlls/cpp/edit.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "editor/light_properties.h"
#include "file_io.h"
#include "plugin_path.h"
#include "scene_light.h"

namespace demo {
namespace {

constexpr double kHitTolerancePx = 8;
const char *kQualityNames[] = {"draft", "preview", "final", "reference"};

struct CairoSurfaceDeleter {
    void operator()(cairo_surface_t *s) const { cairo_surface_destroy(s); }
};

class Editor {
  public:
    explicit Editor(const EditorOptions &o)
        : options_(o),
          plugin_(findPlugin(o.pluginPath)),
          instance_(plugin_),
          api_(instance_),
          edit_(instance_),
          documents_(instance_) {
        svg_ = readFile(o.scene);
        svgDir_ = std::filesystem::absolute(o.scene).parent_path().string();
        scene_ = api_.loadScene(svg_.data(), svg_.size(), svgDir_.c_str());
        info_ = api_.info(scene_);
        profiles_.setObjects(objectsOf(scene_));
        lights_ = resolveSceneLights(instance_, svg_, svgDir_, info_.canvas, {});
        for (const SceneLight &l : lights_.lights)
            gels_.push_back(std::make_shared<dlls::Gel>(loadSceneGel(api_, l, svg_, svgDir_)));
        editOptions_ = edit_.defaultsFor(info_);
        accumulator_ = std::make_unique<dlls::Accumulator>(instance_);
    }

    void build() {
        window_ = gtk_window_new(GTK_WINDOW_TOPLEVEL);
        gtk_window_set_title(GTK_WINDOW(window_), ("dlls-demo edit " + options_.scene).c_str());
        GtkWidget *box = gtk_box_new(GTK_ORIENTATION_VERTICAL, 0);
        area_ = gtk_drawing_area_new();
        gtk_widget_set_size_request(area_, options_.width, options_.height);
        gtk_widget_set_can_focus(area_, TRUE);
        gtk_widget_add_events(area_, GDK_BUTTON_PRESS_MASK | GDK_BUTTON_RELEASE_MASK |
                                         GDK_POINTER_MOTION_MASK | GDK_SCROLL_MASK |
                                         GDK_SMOOTH_SCROLL_MASK | GDK_KEY_PRESS_MASK);
        status_ = gtk_label_new("");
        gtk_label_set_xalign(GTK_LABEL(status_), 0);
        gtk_widget_set_margin_start(status_, 6);
        gtk_box_pack_start(GTK_BOX(box), area_, TRUE, TRUE, 0);
        gtk_box_pack_start(GTK_BOX(box), status_, FALSE, FALSE, 2);
        gtk_container_add(GTK_CONTAINER(window_), box);
        g_signal_connect(window_, "destroy", G_CALLBACK(gtk_main_quit), nullptr);
        g_signal_connect(area_, "draw", G_CALLBACK(+[](GtkWidget *, cairo_t *cr, gpointer self) {
                             static_cast<Editor *>(self)->draw(cr);
                             return TRUE;
                         }),
                         this);
        g_signal_connect(area_, "size-allocate",
                         G_CALLBACK(+[](GtkWidget *, GdkRectangle *a, gpointer self) {
                             static_cast<Editor *>(self)->resize(a->width, a->height);
                         }),
                         this);
        g_signal_connect(area_, "button-press-event",
                         G_CALLBACK(+[](GtkWidget *, GdkEventButton *e, gpointer self) {
                             return static_cast<Editor *>(self)->press(e);
                         }),
                         this);
        g_signal_connect(area_, "button-release-event",
                         G_CALLBACK(+[](GtkWidget *, GdkEventButton *e, gpointer self) {
                             return static_cast<Editor *>(self)->release(e);
                         }),
                         this);
        g_signal_connect(area_, "motion-notify-event",
                         G_CALLBACK(+[](GtkWidget *, GdkEventMotion *e, gpointer self) {
                             return static_cast<Editor *>(self)->motion(e);
                         }),
                         this);
        g_signal_connect(area_, "scroll-event",
                         G_CALLBACK(+[](GtkWidget *, GdkEventScroll *e, gpointer self) {
                             return static_cast<Editor *>(self)->scroll(e);
                         }),
                         this);
        g_signal_connect(window_, "key-press-event",
                         G_CALLBACK(+[](GtkWidget *, GdkEventKey *e, gpointer self) {
                             return static_cast<Editor *>(self)->key(e);
                         }),
                         this);
        gtk_widget_show_all(window_);
        gtk_widget_grab_focus(area_);
    }

  private:
    std::vector<dlls_object_info> objectsOf(const dlls::Scene &scene) const {
        std::vector<dlls_object_info> out;
        for (uint32_t k = 0; k < api_.info(scene).object_count; ++k)
            out.push_back(api_.object(scene, k));
        return out;
    }

    // H / J over a raised object: its profile cycled or varied, the scene loaded again with
    // the edits as overrides (the document itself changes when saved).
    void editProfile(bool cycle) {
        const double x = origin_[0] + pointer_[0] / zoom_, y = origin_[1] + pointer_[1] / zoom_;
        const int k = profiles_.objectAt(x, y);
        if (k < 0) {
            setStatus("no raised object under the pointer");
            return;
        }
        const std::string id = api_.object(scene_, uint32_t(k)).id;
        try {
            const std::string profile = cycle ? profiles_.cycle(k) : profiles_.vary(k);
            scene_ = api_.loadScene(svg_.data(), svg_.size(), svgDir_.c_str(), nullptr, 0, {},
                                    profiles_.overrides());
            info_ = api_.info(scene_);
            profiles_.setObjects(objectsOf(scene_));
            accumulator_ = std::make_unique<dlls::Accumulator>(instance_);
            modified_ = true;
            setStatus(id + ": " + profile);
            if (options_.trace) {
                nlohmann::json j;
                j["event"] = "profile";
                j["object"] = id;
                j["profile"] = profile;
                std::printf("%s\n", j.dump().c_str());
                std::fflush(stdout);
            }
            schedule(false);
        } catch (const std::exception &e) {
            setStatus(std::string("profile: ") + e.what());
        }
    }

    // screen = (canvas - origin) * zoom
    dlls_affine view() const {
        return {zoom_, 0, 0, zoom_, -origin_[0] * zoom_, -origin_[1] * zoom_};
    }

    void fit() {
        if (width_ <= 0 || height_ <= 0) return;
        const dlls_rect_d &c = info_.canvas;
        zoom_ = 0.95 * std::min(width_ / c.width, height_ / c.height);
        origin_[0] = c.x + 0.5 * c.width - 0.5 * width_ / zoom_;
        origin_[1] = c.y + 0.5 * c.height - 0.5 * height_ / zoom_;
    }

    void resize(int w, int h) {
        if (w == width_ && h == height_) return;
        const bool first = width_ == 0;
        width_ = w;
        height_ = h;
        if (first) fit();
        rgba_.assign(size_t(w) * h * 4, 0);
        image_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
        schedule(false);
    }

    // One render pass on idle: coalesces the pointer events that arrive meanwhile.
    void schedule(bool interactive) {
        interactive_ = interactive;
        converged_ = false;
        if (!idle_)
            idle_ = g_idle_add_full(
                G_PRIORITY_DEFAULT_IDLE,
                +[](gpointer self) -> gboolean { return static_cast<Editor *>(self)->pass(); },
                this, nullptr);
    }

    gboolean pass() {
        if (width_ <= 0 || height_ <= 0) {
            idle_ = 0;
            return G_SOURCE_REMOVE;
        }
        // Dragging: preview, or draft for the handles that re-filter the gel (rectangle and
        // blur: draft filters it on a coarser grid, 4x cheaper); resting: the chosen quality.
        uint32_t quality = restQuality_;
        if (interactive_) {
            quality = std::min<uint32_t>(restQuality_, DLLS_QUALITY_PREVIEW);
            const uint32_t h = dragging_ ? drag_.handle : uint32_t(DLLS_HANDLE_NONE);
            if ((h >= DLLS_HANDLE_RECT_MOVE && h <= DLLS_HANDLE_RECT_LEFT) ||
                h == DLLS_HANDLE_BLUR_A || h == DLLS_HANDLE_BLUR_B || h == DLLS_HANDLE_GEL_ROTATE)
                quality = DLLS_QUALITY_DRAFT;
        }
        dlls_image_view composite{rgba_.data(), int64_t(width_) * 4,   width_,
                                  height_,      DLLS_PIXEL_RGBA8_SRGB, 0};
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.quality = quality;
        r.origin[0] = origin_[0];
        r.origin[1] = origin_[1];
        r.scale = zoom_;
        r.window = {0, 0, width_, height_};
        r.seed = 1;
        r.composite = &composite;
        const auto start = std::chrono::steady_clock::now();
        try {
            stats_ = accumulator_->renderPass(scene_, renderSetOf(lights_, gelHandles()), r);
        } catch (const std::exception &e) {
            setStatus(std::string("render failed: ") + e.what());
            idle_ = 0;
            return G_SOURCE_REMOVE;
        }
        frameMs_ =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        lastQuality_ = quality;
        copyToSurface();
        // Preview and draft passes are complete images; a drag shows one per frame.
        converged_ = stats_.converged || quality <= DLLS_QUALITY_PREVIEW;
        updateStatus();
        gtk_widget_queue_draw(area_);
        trace("frame");
        if (converged_ || interactive_) {
            idle_ = 0;
            return G_SOURCE_REMOVE;
        }
        return G_SOURCE_CONTINUE;
    }

    void copyToSurface() {
        cairo_surface_flush(image_.get());
        unsigned char *dst = cairo_image_surface_get_data(image_.get());
        const int stride = cairo_image_surface_get_stride(image_.get());
        // Beyond the canvas the design is transparent: show the window's backdrop there.
        const int backdrop[3] = {46, 46, 51};
        for (int y = 0; y < height_; ++y) {
            const uint8_t *s = &rgba_[size_t(y) * width_ * 4];
            auto *d = reinterpret_cast<uint32_t *>(dst + size_t(y) * stride);
            for (int x = 0; x < width_; ++x) {
                const int a = s[x * 4 + 3];
                uint32_t c[3];
                for (int k = 0; k < 3; ++k)
                    c[k] = uint32_t((s[x * 4 + k] * a + backdrop[k] * (255 - a) + 127) / 255);
                d[x] = (c[0] << 16) | (c[1] << 8) | c[2];
            }
        }
        cairo_surface_mark_dirty(image_.get());
    }

    void draw(cairo_t *cr) {
        cairo_set_source_rgb(cr, 0.18, 0.18, 0.2);
        cairo_paint(cr);
        if (image_) {
            cairo_set_source_surface(cr, image_.get(), 0, 0);
            cairo_paint(cr);
        }
        if (overlayVisible_) {
            const dlls_affine v = view();
            profiles_.drawOverlay(cr, v);
            // The other lights faint and thin, the selected one over them with its handles.
            for (size_t k = 0; k < lights_.lights.size(); ++k) {
                if (k == selected()) continue;
                try {
                    const dlls_overlay_v2 o = edit_.overlay(editLight(k), editOptions_, v);
                    dlls_overlay_style style = dlls_overlay_style_default();
                    style.line_width = 1;
                    style.handle_size = 6;
                    cairo_push_group(cr);
                    dlls_overlay_v2_draw_cairo(cr, &o, &v, DLLS_HANDLE_NONE, &style);
                    cairo_pop_group_to_source(cr);
                    cairo_paint_with_alpha(cr, 0.35);
                } catch (const std::exception &) {
                }
            }
            if (hasLight()) try {
                    const dlls_overlay_v2 o = edit_.overlay(editLight(selected()), editOptions_, v);
                    const dlls_overlay_style style = dlls_overlay_style_default();
                    dlls_overlay_v2_draw_cairo(cr, &o, &v, dragging_ ? drag_.handle : hot_, &style);
                } catch (const std::exception &) {
                    // An invalid light has no overlay; the status line says why.
                }
        }
        // What is on screen now (a test screenshots after this, not after a guessed delay).
        if (image_) trace("drawn");
    }

    static uint32_t modifiers(guint state) {
        uint32_t m = 0;
        if (state & GDK_SHIFT_MASK) m |= DLLS_MODIFIER_SHIFT;
        if (state & GDK_MOD1_MASK) m |= DLLS_MODIFIER_ALT;
        return m;
    }

    gboolean press(GdkEventButton *e) {
        if (e->type != GDK_BUTTON_PRESS) return FALSE;
        gtk_widget_grab_focus(area_);
        uint32_t handle = DLLS_HANDLE_NONE;
        if (e->button == 1 && overlayVisible_) {
            // The selected light's handles first; else a faint one selects its light.
            if (hasLight()) handle = hitTest(selected(), e->x, e->y);
            for (size_t k = 0; handle == DLLS_HANDLE_NONE && k < lights_.lights.size(); ++k)
                if (k != selected() && (handle = hitTest(k, e->x, e->y)) != DLLS_HANDLE_NONE)
                    select(k);
        }
        if (handle != DLLS_HANDLE_NONE) {
            drag_ = edit_.begin(editLight(selected()), editOptions_, view(), handle, e->x, e->y);
            dragging_ = true;
            pushUndo();
        } else if (e->button == 1 || e->button == 2) {
            panning_ = true;
            panStart_[0] = e->x;
            panStart_[1] = e->y;
            originStart_[0] = origin_[0];
            originStart_[1] = origin_[1];
        }
        return TRUE;
    }

    gboolean motion(GdkEventMotion *e) {
        pointer_[0] = e->x;
        pointer_[1] = e->y;
        if (dragging_) {
            setEditLight(edit_.update(drag_, e->x, e->y, modifiers(e->state)));
            modified_ = true;
            schedule(true);
        } else if (panning_) {
            origin_[0] = originStart_[0] - (e->x - panStart_[0]) / zoom_;
            origin_[1] = originStart_[1] - (e->y - panStart_[1]) / zoom_;
            schedule(true);
        } else if (overlayVisible_ && hasLight()) {
            const uint32_t hot = hitTest(selected(), e->x, e->y);
            if (hot != hot_) {
                hot_ = hot;
                gtk_widget_queue_draw(area_);
            }
        }
        return TRUE;
    }

    gboolean release(GdkEventButton *e) {
        if (dragging_) {
            setEditLight(edit_.end(drag_, e->x, e->y, modifiers(e->state)));
            dragging_ = false;
            trace("drag-end");
            schedule(false);
        } else if (panning_) {
            panning_ = false;
            schedule(false);
        }
        return TRUE;
    }

    gboolean scroll(GdkEventScroll *e) {
        double dy = 0;
        if (e->direction == GDK_SCROLL_UP)
            dy = -1;
        else if (e->direction == GDK_SCROLL_DOWN)
            dy = 1;
        else if (e->direction == GDK_SCROLL_SMOOTH)
            dy = e->delta_y;
        if (dy == 0) return FALSE;
        // Zoom about the pointer: the canvas point under it stays put.
        const double factor = std::pow(1.15, -dy);
        const double cx = origin_[0] + e->x / zoom_, cy = origin_[1] + e->y / zoom_;
        zoom_ = std::clamp(zoom_ * factor, 1e-3, 1e4);
        origin_[0] = cx - e->x / zoom_;
        origin_[1] = cy - e->y / zoom_;
        schedule(true);
        scrollRest();
        return TRUE;
    }

    // A wheel has no release: refine once it has been still for a moment.
    void scrollRest() {
        if (restTimer_) g_source_remove(restTimer_);
        restTimer_ = g_timeout_add(
            150,
            +[](gpointer self) -> gboolean {
                auto *editor = static_cast<Editor *>(self);
                editor->restTimer_ = 0;
                editor->schedule(false);
                return G_SOURCE_REMOVE;
            },
            this);
    }

    gboolean key(GdkEventKey *e) {
        const bool ctrl = e->state & GDK_CONTROL_MASK;
        switch (e->keyval) {
            case GDK_KEY_s:
                if (!ctrl) return FALSE;
                save();
                return TRUE;
            case GDK_KEY_e:
                if (!ctrl) return FALSE;
                exportPng();
                return TRUE;
            case GDK_KEY_z:
                if (!ctrl || undo_.empty()) return FALSE;
                std::tie(lights_, gels_) = std::move(undo_.back());
                undo_.pop_back();
                modified_ = true;
                schedule(false);
                trace("lights");
                return TRUE;
            case GDK_KEY_Tab:
            case GDK_KEY_ISO_Left_Tab:
                if (dragging_ || lights_.lights.size() < 2) return TRUE;
                select((selected() + (e->keyval == GDK_KEY_Tab ? 1 : lights_.lights.size() - 1)) %
                       lights_.lights.size());
                return TRUE;
            case GDK_KEY_n:
            case GDK_KEY_N:
                if (dragging_) return FALSE;
                addLight();
                return TRUE;
            case GDK_KEY_p:
            case GDK_KEY_P:
                if (dragging_ || !hasLight()) return FALSE;
                editProperties();
                return TRUE;
            case GDK_KEY_Delete:
                if (dragging_ || !hasLight()) return FALSE;
                removeLight();
                return TRUE;
            case GDK_KEY_1:
            case GDK_KEY_2:
            case GDK_KEY_3:
            case GDK_KEY_4:
                restQuality_ = uint32_t(e->keyval - GDK_KEY_1);
                schedule(false);
                return TRUE;
            case GDK_KEY_o:
            case GDK_KEY_O:
                overlayVisible_ = !overlayVisible_;
                gtk_widget_queue_draw(area_);
                return TRUE;
            case GDK_KEY_h:
            case GDK_KEY_H:
            case GDK_KEY_j:
            case GDK_KEY_J:
                if (dragging_) return FALSE;
                editProfile(e->keyval == GDK_KEY_h || e->keyval == GDK_KEY_H);
                return TRUE;
            case GDK_KEY_f:
            case GDK_KEY_F:
                fit();
                schedule(false);
                return TRUE;
            case GDK_KEY_Escape:
                if (!dragging_) return FALSE;
                setEditLight(drag_.start);
                dragging_ = false;
                undo_.pop_back();
                schedule(false);
                return TRUE;
            default:
                return FALSE;
        }
    }

    std::string savePath() const {
        return options_.saveTo.empty() ? options_.scene : options_.saveTo;
    }

    void save() {
        try {
            const std::string path = savePath();
            const std::string outDir = std::filesystem::absolute(path).parent_path().string();
            dlls_stored_light_set stored = dlls::DocumentApi::emptySet();
            for (size_t c = 0; c < 3; ++c) stored.ambient[c] = lights_.ambient[c];
            for (const SceneLight &l : lights_.lights) {
                // The gel as the saved document should name it (relative to its folder; an
                // embedded one, "#id", as it was).
                const std::string gel = l.gelPath.empty() || l.gelPath[0] == '#'
                                            ? l.gelPath
                                            : gelPathForDocument(l.gelPath, outDir);
                dlls_stored_set_light &s = dlls::DocumentApi::add(stored, l.params, gel, l.name);
                for (size_t c = 0; c < 3; ++c) s.color[c] = l.color[c];
                s.gel_rotation_deg = l.gelRotationDeg;
            }
            // The reshaped tops become the document's data-profile.
            std::vector<char> svg = profiles_.changed()
                                        ? documents_.writeSvgProfiles(svg_, profiles_.overrides())
                                        : svg_;
            writeFileAtomically(path, documents_.writeSvgLights(svg, &stored));
            if (profiles_.changed()) {
                svg_ = std::move(svg);
                profiles_.saved();
            }
            modified_ = false;
            setStatus("saved " + path);
            trace("saved");
        } catch (const std::exception &e) {
            setStatus(std::string("save failed: ") + e.what());
        }
    }

    void exportPng() {
        try {
            const std::string path =
                options_.exportTo.empty()
                    ? (std::filesystem::path(options_.scene).replace_extension(".png")).string()
                    : options_.exportTo;
            // The whole canvas at one pixel per unit, final quality.
            const dlls_rect_d &c = info_.canvas;
            const int w = std::max(1, int(std::ceil(c.width))),
                      h = std::max(1, int(std::ceil(c.height)));
            std::vector<uint8_t> pixels(size_t(w) * h * 4);
            dlls_image_view out{pixels.data(), int64_t(w) * 4, w, h, DLLS_PIXEL_RGBA8_SRGB, 0};
            dlls_render_request r{};
            r.struct_size = sizeof r;
            r.quality = DLLS_QUALITY_FINAL;
            r.origin[0] = c.x;
            r.origin[1] = c.y;
            r.scale = 1;
            r.window = {0, 0, w, h};
            r.composite = &out;
            api_.render(scene_, renderSetOf(lights_, gelHandles()), r);
            api_.writeImage(path, out);
            setStatus("exported " + path);
            trace("exported", path);
        } catch (const std::exception &e) {
            setStatus(std::string("export failed: ") + e.what());
        }
    }

    void updateStatus() {
        char text[640];
        char light[256] = "no light (N adds one)";
        if (hasLight()) {
            const dlls_light_params &p = params();
            const std::string &name = lights_.lights[selected()].name;
            std::snprintf(light, sizeof light,
                          "light %zu/%zu %s  α_s %.3f  blur %.2f×%.2f@%.0f°  α_e %.2f  gel %.1f°",
                          selected() + 1, lights_.lights.size(), name.empty() ? "" : name.c_str(),
                          p.alpha_s, p.blur_a, p.blur_b, p.blur_angle_deg, p.alpha_e,
                          lights_.lights[selected()].gelRotationDeg);
        }
        std::snprintf(text, sizeof text,
                      "%s%s  pass %u  %.1f ms  penumbra %u spp%s  |  zoom %.0f%%  |  %s%s",
                      kQualityNames[lastQuality_], dragging_ ? " (dragging)" : "", stats_.pass,
                      frameMs_, stats_.penumbra_samples, converged_ ? "  converged" : "",
                      zoom_ * 100, light, modified_ ? "  [modified]" : "");
        setStatus(text);
    }

    // The light set: the selected light's handles are the live ones.
    bool hasLight() const { return !lights_.lights.empty(); }
    size_t selected() const { return lights_.selected; }
    dlls_light_params &params() { return lights_.lights[selected()].params; }
    // The light as dlls.edit/2 takes it (the gel's rotation with the gestures).
    dlls_edit_light editLight(size_t light) const {
        return dlls::EditApi::light(lights_.lights[light].params,
                                    lights_.lights[light].gelRotationDeg);
    }
    void setEditLight(const dlls_edit_light &l) {
        params() = l.params;
        lights_.lights[selected()].gelRotationDeg = l.gel_rotation_deg;
    }
    uint32_t hitTest(size_t light, double x, double y) {
        return edit_.hitTest(editLight(light), editOptions_, view(), x, y, kHitTolerancePx);
    }
    void select(size_t light) {
        lights_.selected = light;
        hot_ = DLLS_HANDLE_NONE;
        updateStatus();
        gtk_widget_queue_draw(area_);
        trace("lights");
    }
    std::vector<dlls_gel> gelHandles() const {
        std::vector<dlls_gel> handles;
        for (const auto &g : gels_) handles.push_back(g->get());
        return handles;
    }
    void pushUndo() { undo_.emplace_back(lights_, gels_); }
    // N: a new white light on the whole canvas, named uniquely, selected.
    void addLight() {
        if (lights_.lights.size() >= DLLS_MAX_LIGHTS) {
            setStatus("a scene has at most 16 lights");
            return;
        }
        pushUndo();
        SceneLight light = defaultSceneLight(dlls::LightApi(instance_), info_.canvas);
        for (int n = int(lights_.lights.size()) + 1;; ++n) {
            light.name = "light-" + std::to_string(n);
            if (std::none_of(lights_.lights.begin(), lights_.lights.end(),
                             [&](const SceneLight &l) { return l.name == light.name; }))
                break;
        }
        lights_.lights.push_back(std::move(light));
        gels_.push_back(std::make_shared<dlls::Gel>());
        modified_ = true;
        select(lights_.lights.size() - 1);
        schedule(false);
    }
    // P: the selected light's name and colour, in a dialog.
    void editProperties() {
        SceneLight &light = lights_.lights[selected()];
        const LightProperties start{light.name, light.color};
        const auto check = [&](const LightProperties &p) -> std::string {
            if (p.name.size() > DLLS_MAX_LIGHT_NAME_BYTES)
                return "a name has at most " + std::to_string(DLLS_MAX_LIGHT_NAME_BYTES) + " bytes";
            for (size_t k = 0; k < lights_.lights.size(); ++k)
                if (k != selected() && !p.name.empty() && lights_.lights[k].name == p.name)
                    return "light " + std::to_string(k + 1) + " is named \"" + p.name + "\"";
            for (double c : p.color)
                if (!(c >= 0 && c <= DLLS_MAX_LIGHT_COLOR)) return "the colour is out of range";
            return "";
        };
        const auto edited =
            runLightProperties(GTK_WINDOW(window_), start, check, [&] { trace("properties"); });
        if (!edited || (edited->name == start.name && edited->color == start.color)) return;
        pushUndo();
        light.name = edited->name;
        light.color = edited->color;
        modified_ = true;
        updateStatus();
        schedule(false);
        trace("lights");
    }
    // Delete: the selected light goes (Ctrl+Z brings it back).
    void removeLight() {
        pushUndo();
        lights_.lights.erase(lights_.lights.begin() + long(selected()));
        gels_.erase(gels_.begin() + long(selected()));
        lights_.selected =
            lights_.lights.empty() ? 0 : std::min(selected(), lights_.lights.size() - 1);
        modified_ = true;
        select(selected());
        schedule(false);
    }
    void setStatus(const std::string &text) {
        gtk_label_set_text(GTK_LABEL(status_), text.c_str());
    }

    // One JSON line on stdout per event (--trace), with the handles where they are drawn.
    void trace(const char *event, const std::string &path = {}) {
        if (!options_.trace) return;
        nlohmann::json j;
        j["event"] = event;
        j["quality"] = kQualityNames[lastQuality_];
        j["converged"] = converged_;
        j["dragging"] = dragging_;
        j["overlay"] = overlayVisible_;
        j["view"] = {zoom_, origin_[0], origin_[1], width_, height_};
        if (event == std::string("saved")) j["path"] = savePath();
        if (!path.empty()) j["path"] = path;
        j["lights"] = lights_.lights.size();
        j["selected"] = selected();
        if (hasLight()) {
            j["name"] = lights_.lights[selected()].name;
            j["color"] = lights_.lights[selected()].color;
        }
        if (hasLight()) try {
                const dlls_overlay_v2 ov =
                    edit_.overlay(editLight(selected()), editOptions_, view());
                const dlls_overlay &o = ov.overlay;
                j["handles"]["rotate"] = {ov.rotate.screen[0], ov.rotate.screen[1]};
                j["gel_rotation"] = ov.gel_rotation_deg;
                for (const auto &[name, h] : {std::pair{"shadow", DLLS_HANDLE_SHADOW},
                                              {"blur_a", DLLS_HANDLE_BLUR_A},
                                              {"blur_b", DLLS_HANDLE_BLUR_B},
                                              {"move", DLLS_HANDLE_RECT_MOVE},
                                              {"bottom_right", DLLS_HANDLE_RECT_BOTTOM_RIGHT}})
                    j["handles"][name] = {o.handles[h].screen[0], o.handles[h].screen[1]};
            } catch (const std::exception &) {
            }
        std::printf("%s\n", j.dump().c_str());
        std::fflush(stdout);
    }

    EditorOptions options_;
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::RenderApi api_;
    dlls::EditApi edit_;
    dlls::DocumentApi documents_;
    std::vector<char> svg_;
    std::string svgDir_;
    dlls::Scene scene_;
    dlls_scene_info info_{};
    SceneLights lights_;
    std::vector<std::shared_ptr<dlls::Gel>> gels_;  // lights_'s, in its order
    dlls_edit_options editOptions_{};
    std::unique_ptr<dlls::Accumulator> accumulator_;
    ProfileEditor profiles_;
    double pointer_[2] = {0, 0};  // the pointer, screen pixels
    std::vector<std::pair<SceneLights, std::vector<std::shared_ptr<dlls::Gel>>>> undo_;

    GtkWidget *window_ = nullptr, *area_ = nullptr, *status_ = nullptr;
    std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter> image_;
    std::vector<uint8_t> rgba_;
    int width_ = 0, height_ = 0;
    double zoom_ = 1, origin_[2] = {0, 0};
    guint idle_ = 0, restTimer_ = 0;
    bool interactive_ = false, converged_ = false, dragging_ = false, panning_ = false;
    bool overlayVisible_ = true, modified_ = false;
    dlls_drag_v2 drag_{};
    uint32_t hot_ = DLLS_HANDLE_NONE;
    double panStart_[2] = {0, 0}, originStart_[2] = {0, 0};
    uint32_t restQuality_ = DLLS_QUALITY_FINAL, lastQuality_ = DLLS_QUALITY_PREVIEW;
    dlls_render_stats stats_{};
    double frameMs_ = 0;
};

}  // namespace

int runEditor(const EditorOptions &options) {
    int argc = 0;
    char **argv = nullptr;
    if (!gtk_init_check(&argc, &argv))
        throw std::runtime_error("cannot open a display (is DISPLAY set?)");
    Editor editor(options);
    editor.build();
    gtk_main();
    return 0;
}

}  // namespace demo
