#include "light_json.h"

#include <cmath>

namespace demo {
namespace {

// JSON has no infinity: a value that overflowed is reported as null.
nlohmann::ordered_json number(double value) {
    return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json();
}

template <size_t N>
nlohmann::ordered_json array(const double (&values)[N]) {
    auto json = nlohmann::ordered_json::array();
    for (double v : values) json.push_back(number(v));
    return json;
}

}  // namespace

nlohmann::ordered_json lightToJson(const dlls_light_params &p, const dlls_light_derived &d) {
    const bool atInfinity = (d.flags & DLLS_EMITTER_AT_INFINITY) != 0;
    const bool zeroArea = (d.flags & DLLS_EMITTER_ZERO_AREA) != 0;
    const nlohmann::ordered_json null;
    nlohmann::ordered_json j;
    j["omega_l"] = array(d.omega_l);
    j["gel_center"] = array(d.gel_center);
    j["gel_size"] = array(d.gel_size);
    j["emitter_center"] = atInfinity ? null : array(d.emitter_center);
    j["emitter_semi_axes"] = atInfinity ? null : array(d.emitter_semi_axes);
    j["z_e"] = atInfinity ? null : number(d.z_e);
    j["L_e_paper"] = zeroArea ? null : number(d.L_e_paper);
    j["L_e_exact"] = zeroArea ? null : number(d.L_e_exact);
    j["center_irradiance_paper"] = number(d.center_irradiance_paper);
    j["normalization_factor"] = number(d.normalization_factor);
    j["emitter_kind"] = atInfinity ? (zeroArea ? "point_at_infinity" : "distant_ellipse")
                                   : (zeroArea ? "point" : "ellipse");
    j["emitter_angle_deg"] = number(d.emitter_angle_deg);
    j["shadow_dir"] = array(d.shadow_dir);
    j["tan_theta"] = number(d.tan_theta);
    j["texture_center"] = {p.texture_rect.x + 0.5 * p.texture_rect.width,
                           p.texture_rect.y + 0.5 * p.texture_rect.height};
    j["texture_size"] = {p.texture_rect.width, p.texture_rect.height};
    j["alpha_s"] = p.alpha_s;
    j["alpha_e"] = p.alpha_e;
    j["blur"] = {p.blur_a, p.blur_b, p.blur_angle_deg};
    j["gel_height"] = d.gel_height;
    j["intensity"] = p.intensity;
    j["ambient"] = p.ambient;
    j["normalization"] = p.normalization == DLLS_NORMALIZE_PAPER ? "paper" : "exact";
    return j;
}

}  // namespace demo
