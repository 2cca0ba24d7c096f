// Finds the installed plugin through the loader's search path and renders one pixel.
#include <dlls/cpp/dlls.hpp>

#include <cstdio>
#include <string>

int main() {
    try {
        const std::string path = dlls::findPluginModule();
        const dlls::Plugin plugin(path);
        const dlls::Instance instance(plugin);
        const dlls::RenderApi api(instance);
        const std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 4 3'/>";
        const dlls::Scene scene = api.loadScene(svg.data(), svg.size());
        dlls_light_params light = dlls::LightApi(instance).defaults();
        light.texture_rect = {0, 0, 4, 3};
        float e[4 * 3 * 3] = {};
        dlls_image_view view{e, 4 * 12, 4, 3, DLLS_PIXEL_RGB_F32, 0};
        dlls_render_request request{};
        request.struct_size = sizeof request;
        request.quality = DLLS_QUALITY_DRAFT;
        request.scale = 1;
        request.window = {0, 0, 4, 3};
        request.irradiance = &view;
        api.render(scene, light, nullptr, request);
        std::printf("cpp host: %s ABI %s, E = %.3f\n", path.c_str(),
                    dlls::versionString(plugin.entry().abi_version).c_str(), e[(1 * 4 + 2) * 3]);
        return e[(1 * 4 + 2) * 3] > 0.99f && e[(1 * 4 + 2) * 3] < 1.01f ? 0 : 1;
    } catch (const dlls::Failure &f) {
        std::fprintf(stderr, "cpp host: %s\n", f.what());
        return 1;
    }
}
