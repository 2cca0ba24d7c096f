/* A host written in C99 against the public headers only: loads the plugin with dlopen,
 * checks the version, derives a light, and checks the error path. Exit 0 on success. */
#include <dlfcn.h>
#include <dlls/dlls.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures = 0;
#define CHECK(cond)                                                           \
    do {                                                                      \
        if (!(cond)) {                                                        \
            fprintf(stderr, "%s:%d: CHECK(%s)\n", __FILE__, __LINE__, #cond); \
            ++failures;                                                       \
        }                                                                     \
    } while (0)

int main(int argc, char **argv) {
    void *module;
    const dlls_plugin_entry *entry;
    const dlls_core_v1 *core;
    const dlls_light_v1 *light;
    dlls_instance inst = NULL;
    dlls_light_params params;
    dlls_light_derived derived;
    char message[256];

    if (argc < 2) return 2;
    module = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!module) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 1;
    }
    entry = (const dlls_plugin_entry *)dlsym(module, DLLS_ENTRY_SYMBOL);
    CHECK(entry != NULL);
    if (!entry) return 1;
    CHECK(dlls_version_is_compatible(entry->abi_version));
    CHECK(entry->init() == DLLS_OK);
    core = (const dlls_core_v1 *)entry->get_interface(DLLS_CORE_ID);
    light = (const dlls_light_v1 *)entry->get_interface(DLLS_LIGHT_ID);
    CHECK(core != NULL && light != NULL);
    if (!core || !light) return 1;
    CHECK(core->instance_create(NULL, &inst) == DLLS_OK);

    memset(&params, 0, sizeof params);
    params.struct_size = sizeof params;
    CHECK(light->params_default(inst, &params) == DLLS_OK);
    CHECK(params.alpha_s == 0.8 && params.ambient == 0.2 && params.intensity == 1.0);
    params.alpha_s = 0.5;
    params.blur_a = 10;
    params.blur_b = 10;

    memset(&derived, 0, sizeof derived);
    derived.struct_size = sizeof derived;
    CHECK(light->derive(inst, &params, &derived) == DLLS_OK);
    CHECK(fabs(derived.omega_l[2] - 0.5) < 1e-15);
    CHECK(fabs(derived.tan_theta - sqrt(3.0)) < 1e-12);
    CHECK(derived.flags == DLLS_EMITTER_AT_INFINITY);
    CHECK(derived.center_irradiance_paper > 0.99 && derived.center_irradiance_paper < 1.01);

    params.alpha_s = 2.0;
    CHECK(light->derive(inst, &params, &derived) == DLLS_ERR_INVALID_ARGUMENT);
    CHECK(core->last_error(inst, message, sizeof message) > 0);
    CHECK(strstr(message, "alpha_s") != NULL);
    CHECK(strcmp(core->result_name(DLLS_ERR_INVALID_ARGUMENT), "DLLS_ERR_INVALID_ARGUMENT") == 0);

    /* Render a small scene through the ABI, from C. */
    {
        static const char svg[] =
            "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
            "<rect x='10' y='10' width='8' height='8' data-height='6'/></svg>";
        const dlls_scene_v1 *scenes = (const dlls_scene_v1 *)entry->get_interface(DLLS_SCENE_ID);
        const dlls_render_v1 *render = (const dlls_render_v1 *)entry->get_interface(DLLS_RENDER_ID);
        dlls_scene_desc desc;
        dlls_scene scene = NULL;
        dlls_scene_info info;
        dlls_render_request request;
        dlls_image_view view;
        static float irradiance[40 * 30 * 3];
        CHECK(scenes != NULL && render != NULL);
        if (!scenes || !render) return 1;
        memset(&desc, 0, sizeof desc);
        desc.struct_size = sizeof desc;
        desc.svg_data = (const uint8_t *)svg;
        desc.svg_size = sizeof svg - 1;
        CHECK(scenes->create(inst, &desc, &scene) == DLLS_OK);
        memset(&info, 0, sizeof info);
        info.struct_size = sizeof info;
        CHECK(scenes->get_info(inst, scene, &info) == DLLS_OK);
        CHECK(info.object_count == 1 && info.canvas.width == 40 && info.tallest_top == 6);

        CHECK(light->params_default(inst, &params) == DLLS_OK);
        params.texture_rect = info.canvas;
        params.alpha_s = 1.0; /* overhead: the shadow is the footprint */
        memset(&view, 0, sizeof view);
        view.pixels = irradiance;
        view.row_bytes = 40 * 3 * (int64_t)sizeof(float);
        view.width = 40;
        view.height = 30;
        view.format = DLLS_PIXEL_RGB_F32;
        memset(&request, 0, sizeof request);
        request.struct_size = sizeof request;
        request.quality = DLLS_QUALITY_DRAFT;
        request.scale = 1.0;
        request.window.x1 = 40;
        request.window.y1 = 30;
        request.irradiance = &view;
        CHECK(render->render(inst, scene, &params, NULL, &request, NULL) == DLLS_OK);
        CHECK(irradiance[(14 * 40 + 14) * 3] == 0.0f);            /* under the block */
        CHECK(fabs(irradiance[(25 * 40 + 30) * 3] - 1.0) < 1e-3); /* open canvas */
        scenes->destroy(scene);
    }

    core->instance_destroy(inst);
    entry->deinit();
    dlclose(module);
    if (failures == 0) printf("c host: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
