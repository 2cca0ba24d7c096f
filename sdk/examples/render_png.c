/* render_png: a complete host in C. Finds the installed plugin, loads an SVG scene, lights it
 * with a soft sun over the whole canvas and writes the lit design as a PNG.
 *
 *   render_png SCENE.svg OUT.png [PIXELS_PER_UNIT]
 *
 * Build it with CMake (this folder's CMakeLists.txt: find_package(dlls)) or with pkg-config:
 *   cc -std=c99 $(pkg-config --cflags dlls) render_png.c -o render_png $(pkg-config --libs dlls)
 */
#include <dlls/dlls_loader.h> /* first: it asks for POSIX */

#include <stdio.h>
#include <stdlib.h>

/* The file's bytes (free them), or NULL. */
static uint8_t *read_file(const char *path, uint64_t *size) {
    FILE *f = fopen(path, "rb");
    uint8_t *bytes = NULL;
    long length;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (length = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (bytes = malloc((size_t)length + 1)) != NULL &&
        fread(bytes, 1, (size_t)length, f) != (size_t)length) {
        free(bytes);
        bytes = NULL;
    }
    if (bytes) *size = (uint64_t)length;
    fclose(f);
    return bytes;
}

/* The folder of `path` (into `folder`), for the document's relative references. */
static void folder_of(const char *path, char *folder, size_t size) {
    const char *slash = strrchr(path, '/');
    const size_t length = slash ? (size_t)(slash - path) : 1;
    snprintf(folder, size, "%.*s", (int)length, slash ? path : ".");
}

int main(int argc, char **argv) {
    char plugin[4096], why[1024], folder[4096];
    void *module = NULL;
    const dlls_plugin_entry *entry;
    const dlls_core_v1 *core;
    const dlls_light_v1 *light;
    const dlls_scene_v1 *scenes;
    const dlls_render_v1 *render;
    const dlls_image_io_v1 *images;
    dlls_instance inst = NULL;
    dlls_scene scene = NULL;
    dlls_scene_desc desc;
    dlls_scene_info info;
    dlls_light_params params;
    dlls_render_request request;
    dlls_image_view view;
    uint8_t *svg, *pixels = NULL;
    uint64_t size = 0;
    double scale = argc > 3 ? atof(argv[3]) : 1.0;
    int width, height, status = 1;

    if (argc < 3 || !(scale > 0)) {
        fprintf(stderr, "usage: render_png SCENE.svg OUT.png [PIXELS_PER_UNIT]\n");
        return 2;
    }
    if (!dlls_find_plugin(plugin, sizeof plugin, why, sizeof why) ||
        !(entry = dlls_load_plugin(plugin, &module, why, sizeof why))) {
        fprintf(stderr, "render_png: %s\n", why);
        return 1;
    }
    core = (const dlls_core_v1 *)entry->get_interface(DLLS_CORE_ID);
    light = (const dlls_light_v1 *)entry->get_interface(DLLS_LIGHT_ID);
    scenes = (const dlls_scene_v1 *)entry->get_interface(DLLS_SCENE_ID);
    render = (const dlls_render_v1 *)entry->get_interface(DLLS_RENDER_ID);
    images = (const dlls_image_io_v1 *)entry->get_interface(DLLS_IMAGE_IO_ID);
    if (!core || !light || !scenes || !render || !images || core->instance_create(NULL, &inst)) {
        fprintf(stderr, "render_png: %s lacks an interface this host needs\n", plugin);
        dlls_unload_plugin(entry, module);
        return 1;
    }
    if (!(svg = read_file(argv[1], &size))) {
        fprintf(stderr, "render_png: cannot read %s\n", argv[1]);
        goto done;
    }
    folder_of(argv[1], folder, sizeof folder);
    memset(&desc, 0, sizeof desc);
    desc.struct_size = sizeof desc;
    desc.svg_data = svg;
    desc.svg_size = size;
    desc.base_dir = folder;
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    if (scenes->create(inst, &desc, &scene) != DLLS_OK ||
        scenes->get_info(inst, scene, &info) != DLLS_OK)
        goto failed;

    params.struct_size = sizeof params;
    if (light->params_default(inst, &params) != DLLS_OK) goto failed;
    params.texture_rect = info.canvas; /* the gel (white) over the whole canvas */
    params.shadow_dir[0] = 1;
    params.shadow_dir[1] = 0.6;
    params.alpha_s = 0.7;
    params.blur_a = params.blur_b = 0.01 * info.canvas.width;

    width = (int)(info.canvas.width * scale + 0.999);
    height = (int)(info.canvas.height * scale + 0.999);
    if (!(pixels = malloc((size_t)width * (size_t)height * 4))) goto done;
    memset(&view, 0, sizeof view);
    view.pixels = pixels;
    view.row_bytes = (int64_t)width * 4;
    view.width = width;
    view.height = height;
    view.format = DLLS_PIXEL_RGBA8_SRGB;
    memset(&request, 0, sizeof request);
    request.struct_size = sizeof request;
    request.quality = DLLS_QUALITY_FINAL;
    request.origin[0] = info.canvas.x;
    request.origin[1] = info.canvas.y;
    request.scale = scale;
    request.window.x1 = width;
    request.window.y1 = height;
    request.composite_mode = DLLS_COMPOSITE_UNDER_ART;
    request.composite = &view;
    if (render->render(inst, scene, &params, NULL, &request, NULL) != DLLS_OK ||
        images->write(inst, argv[2], &view) != DLLS_OK)
        goto failed;
    printf("render_png: %s, %d x %d, with %s\n", argv[2], width, height, plugin);
    status = 0;
    goto done;
failed:
    core->last_error(inst, why, sizeof why);
    fprintf(stderr, "render_png: %s\n", why);
done:
    if (scene) scenes->destroy(scene);
    free(pixels);
    free(svg);
    core->instance_destroy(inst);
    dlls_unload_plugin(entry, module);
    return status;
}
