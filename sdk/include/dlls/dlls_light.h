/** @file
 * dlls_light.h: "dlls.light/1": the Dual-Layer Light Source from canvas-space gestures.
 *
 * Units: canvas units are SVG user units (x right, y down); z is height above the canvas.
 * Angles are degrees, measured from +x toward +y (clockwise on screen), like SVG rotate().
 *
 * One struct-size rule for every struct that starts with struct_size (tested for each):
 *   - struct_size smaller than the 1.0 layout fails with DLLS_ERR_STRUCT_SIZE;
 *   - inputs: the plugin reads the prefix it knows; a larger struct (from newer headers) is
 *     accepted only if the bytes it does not know are zero (else DLLS_ERR_UNSUPPORTED);
 *   - outputs: the plugin writes min(struct_size, its own size) bytes and zeroes the rest of
 *     the caller's struct_size (newer fields read as "not provided"); struct_size is kept.
 * Every field documented "must be 0" / "reserved" in an input is checked
 * (DLLS_ERR_INVALID_ARGUMENT). dlls_light_params is frozen: it is embedded by value in
 * dlls_stored_light and dlls_drag, so its layout never changes; new light fields will come
 * with a new struct and interface version.
 */
#ifndef DLLS_LIGHT_H
#define DLLS_LIGHT_H

#include "dlls_core.h"
#include "dlls_types.h"

DLLS_EXTERN_C_BEGIN

#define DLLS_LIGHT_ID "dlls.light/1"

/** How the emitted radiance L_e is chosen so that the centre stays at intensity. */
enum {
    /** L_e makes the exact unshadowed white-gel irradiance at the texture centre equal
     * intensity. */
    DLLS_NORMALIZE_EXACT = 0,
    /** The poster's small-emitter formula L_e = I z_g^2 / (pi (1-a_e)^2 a_s^4 k_a k_b). */
    DLLS_NORMALIZE_PAPER = 1
};

/** The designer's gestures. Fill with light->params_default, then edit. */
typedef struct dlls_light_params {
    uint32_t struct_size;     /**< sizeof(dlls_light_params) */
    uint32_t normalization;   /**< DLLS_NORMALIZE_* */
    dlls_rect_d texture_rect; /**< where the gel lands on the canvas; width, height > 0 */
    double shadow_dir[2]; /**< direction shadows fall; any length > 0 (zero only if alpha_s 1) */
    double alpha_s;       /**< shadow length: cos of the light's angle from the normal, (0, 1] */
    double blur_a;        /**< semi-axis of the blur ellipse on the canvas along blur_angle, >= 0 */
    double blur_b;        /**< the other semi-axis, >= 0 */
    double blur_angle_deg; /**< angle of the blur_a axis */
    double alpha_e;        /**< emitter ratio z_g / z_e in [0, 1); 0 = emitter at infinity */
    double gel_height;     /**< z_g > 0; 0 = automatic (1.5 x the tallest object top, else 100) */
    double intensity;      /**< irradiance at the texture centre, white gel, unshadowed; > 0 */
    double ambient;        /**< light reaching full shadow, as a fraction, [0, 1] */
} dlls_light_params;

/** Gel height used when gel_height is 0 and no scene tells the tallest object. */
#define DLLS_DEFAULT_GEL_HEIGHT 100.0
/** The smallest alpha_s accepted: shadows up to 1e9 times an object's height. */
#define DLLS_MIN_ALPHA_S 1e-9
/** The domain of lengths (canvas units), so that every derived quantity stays finite:
 * texture_rect width and height and a non-zero gel_height in [DLLS_MIN_LENGTH,
 * DLLS_MAX_LENGTH]; blur_a, blur_b in [0, DLLS_MAX_LENGTH]; |texture_rect.x|, |.y| at most
 * DLLS_MAX_COORDINATE; intensity in (0, DLLS_MAX_INTENSITY] (irradiance stays a finite float).
 * validate and derive accept exactly the same lights. */
#define DLLS_MIN_LENGTH 1e-12
#define DLLS_MAX_LENGTH 1e12
#define DLLS_MAX_COORDINATE 1e15
#define DLLS_MAX_INTENSITY 1e30

enum {
    DLLS_EMITTER_AT_INFINITY = 1u << 0, /**< alpha_e == 0: parallel light, no emitter position */
    DLLS_EMITTER_ZERO_AREA =
        1u << 1 /* blur_a * blur_b == 0: a point (or segment) emitter, no L_e */
};

/** The derived 3-D light (docs/design.md, "The light, from canvas gestures"). Fields that do not
 * exist for this light (see flags) are 0. */
typedef struct dlls_light_derived {
    uint32_t struct_size; /**< sizeof(dlls_light_derived) */
    uint32_t flags;       /**< DLLS_EMITTER_* */
    double omega_l[3];    /**< unit direction from the canvas toward the light */
    double shadow_dir[2]; /**< normalized shadow direction s */
    double tan_theta;     /**< shadow length per unit height, sqrt(1 - a_s^2) / a_s */
    double gel_height;    /**< z_g actually used */
    double gel_center[3];
    double gel_size[2];          /**< (1 - alpha_e) * texture size */
    double emitter_center[3];    /**< 0 when DLLS_EMITTER_AT_INFINITY */
    double emitter_semi_axes[2]; /**< (1/alpha_e - 1) * (blur_a, blur_b); 0 at infinity */
    double emitter_angle_deg;
    double z_e;       /**< z_g / alpha_e; 0 when DLLS_EMITTER_AT_INFINITY */
    double L_e_paper; /**< 0 when DLLS_EMITTER_ZERO_AREA; +inf if it overflows */
    double L_e_exact; /**< 0 when DLLS_EMITTER_ZERO_AREA; +inf if it overflows */
    /** Exact unshadowed white-gel irradiance at the texture centre under L_e_paper, relative to
     * intensity (1 for a point emitter). */
    double center_irradiance_paper;
    /** N in E = intensity * N * mean_kappa[f_t V (cos/alpha_s)^4]: 1 for the paper's
     * normalization, 1 / center_irradiance_paper for the exact one. */
    double normalization_factor;
} dlls_light_derived;

/** The slope-form quantities of one ray from canvas point p toward the emitter sample whose
 * image in the canvas blur kernel is kappa (docs/design.md, "The maths"). */
typedef struct dlls_ray_eval {
    uint32_t struct_size;  /**< sizeof(dlls_ray_eval) */
    uint32_t inside_gel;   /**< 1 when gel_uv is inside [0,1]^2 (light passes the gel) */
    double slope[2];       /**< horizontal displacement per unit height toward the light */
    double gel_uv[2];      /**< gel coordinate; (0,0) = top-left of the texture */
    double geometry_ratio; /**< G / G_c = (cos(theta) / alpha_s)^4 */
} dlls_ray_eval;

typedef struct dlls_light_v1 {
    /** [any-thread] Fills *params with the defaults: texture_rect 0,0,100,100; shadow_dir 1,1;
     * alpha_s 0.8; no blur; alpha_e 0; gel_height 0 (automatic); intensity 1; ambient 0.2;
     * exact normalization. params->struct_size must be set by the caller. */
    dlls_result(DLLS_ABI *params_default)(dlls_instance inst, dlls_light_params *params);

    /** [any-thread] DLLS_OK when every value is in its domain; otherwise
     * DLLS_ERR_INVALID_ARGUMENT and a last_error message that names the value. */
    dlls_result(DLLS_ABI *validate)(dlls_instance inst, const dlls_light_params *params);

    /** [any-thread] Derives the 3-D light. Fails like validate. */
    dlls_result(DLLS_ABI *derive)(dlls_instance inst, const dlls_light_params *params,
                                  dlls_light_derived *out);

    /** [any-thread] The shadow handle: an object of height reference_height casts a shadow of
     * length shadow_length, so alpha_s = h / sqrt(l^2 + h^2). l >= 0, h > 0. */
    dlls_result(DLLS_ABI *alpha_s_from_shadow_length)(dlls_instance inst, double shadow_length,
                                                      double reference_height, double *alpha_s);
    /** [any-thread] The inverse: l = h sqrt(1 - a_s^2) / a_s. */
    dlls_result(DLLS_ABI *shadow_length_from_alpha_s)(dlls_instance inst, double alpha_s,
                                                      double reference_height,
                                                      double *shadow_length);

    /** [any-thread] Slope, gel coordinate and geometry ratio of the ray from canvas point p
     * toward the emitter sample kappa (a point of the blur ellipse, relative to its centre). */
    dlls_result(DLLS_ABI *evaluate_ray)(dlls_instance inst, const dlls_light_params *params,
                                        const double p[2], const double kappa[2],
                                        dlls_ray_eval *out);
} dlls_light_v1;

/** "dlls.light_fields/1" (1.7): the light's parameters described, one row each, so that a host
 * builds its panels, help and checks from the plugin instead of copying them. Row i names a
 * member of dlls_light_params (DLLS_FIELD_IN_PARAMS) or one beside `params` in the light
 * structs of 1.6 (dlls_set_light, dlls_stored_set_light, dlls_edit_light); rows sharing a
 * json_key are that light-JSON key's array, in order. validate accepts a value exactly when
 * it is finite and within [minimum, maximum] (exclusive where flagged; 0 too where
 * DLLS_FIELD_ZERO_IS_AUTOMATIC), plus the one rule between fields: shadow_dir may be zero only
 * when alpha_s is 1. */
#define DLLS_LIGHT_FIELDS_ID "dlls.light_fields/1"

enum {
    DLLS_FIELD_MIN_EXCLUSIVE = 1u << 0,
    DLLS_FIELD_MAX_EXCLUSIVE = 1u << 1,
    DLLS_FIELD_ZERO_IS_AUTOMATIC = 1u << 2, /**< 0 is accepted: "the plugin chooses" */
    DLLS_FIELD_CHOICE = 1u << 3,            /**< an integer 0 .. maximum, spelled by choices */
    DLLS_FIELD_IN_PARAMS = 1u << 4,         /**< a member of dlls_light_params */
    DLLS_FIELD_JSON_SINGLE = 1u << 5,       /**< written in the one-light form "dlls.light" */
    DLLS_FIELD_JSON_SET = 1u << 6           /**< written in a set's entries "dlls.lights" */
};

/** Strings are UTF-8, NUL-terminated, owned by the module and valid while it is loaded. */
typedef struct dlls_light_field_info {
    uint32_t struct_size; /**< sizeof(dlls_light_field_info) */
    uint32_t flags;       /**< DLLS_FIELD_* */
    const char *name;     /**< the C member as messages name it: "alpha_s", "texture_rect.width" */
    const char *unit;     /**< "canvas" (canvas units), "deg" (degrees) or "" (a pure number) */
    const char *domain;   /**< the accepted values as a reader writes them: "[0, 1)" */
    const char *summary;  /**< one line for a help text or a tooltip */
    const char *json_key; /**< its key in the light JSON */
    const char *choices;  /**< DLLS_FIELD_CHOICE: the spellings by value, '|'-separated; else "" */
    int32_t json_index;   /**< its position in json_key's array; -1 when json_key is a number */
    uint32_t reserved;    /**< 0 */
    double minimum;       /**< -HUGE_VAL / HUGE_VAL: no bound (the value must still be finite) */
    double maximum;
    double default_value; /**< as params_default (and 0 for the members beside params) */
} dlls_light_field_info;

typedef struct dlls_light_fields_v1 {
    /** [any-thread] The number of rows. */
    dlls_result(DLLS_ABI *count)(dlls_instance inst, uint32_t *count);
    /** [any-thread] Row index (< count); out->struct_size must be set. */
    dlls_result(DLLS_ABI *info)(dlls_instance inst, uint32_t index, dlls_light_field_info *out);
} dlls_light_fields_v1;

DLLS_EXTERN_C_END

#endif /* DLLS_LIGHT_H */
