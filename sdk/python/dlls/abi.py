"""The C ABI's structs and function tables, declared once for ctypes.

Every Structure here is checked against the C headers, size and every field's offset, by
tests/python/test_layout.py (it compiles a C program from these declarations). Names match
the headers: dlls_light_params here is `struct dlls_light_params` there.
"""
import ctypes as C
import difflib

result = C.c_int32
bool32 = C.c_uint32
instance = C.c_void_p
scene = C.c_void_p
gel = C.c_void_p
accumulator = C.c_void_p

CORE_ID = b"dlls.core/1"
LIGHT_ID = b"dlls.light/1"
SCENE_ID = b"dlls.scene/1"
GEL_ID = b"dlls.gel/1"
GEL_V2_ID = b"dlls.gel/2"
GEL_V3_ID = b"dlls.gel/3"
RENDER_ID = b"dlls.render/1"
IMAGE_IO_ID = b"dlls.image-io/1"
IMAGE_IO_V2_ID = b"dlls.image-io/2"
PROGRESSIVE_ID = b"dlls.progressive/1"
DOCUMENT_ID = b"dlls.document/1"
RENDER_V2_ID = b"dlls.render/2"
PROGRESSIVE_V2_ID = b"dlls.progressive/2"
DOCUMENT_V2_ID = b"dlls.document/2"
LIGHT_FIELDS_ID = b"dlls.light_fields/1"
ENTRY_SYMBOL = "dlls_entry"
ABI_MAJOR = 1

OK = 0
ERR_LIMIT = 11
PIXEL_RGB_F32, PIXEL_RGBA_F32, PIXEL_RGBA8_SRGB = 1, 2, 3
QUALITY = {"draft": 0, "preview": 1, "final": 2, "reference": 3}
COMPOSITE_UNDER_ART, COMPOSITE_LIGHT_ART, COMPOSITE_LIGHT_MAP, COMPOSITE_LIGHT_BRIGHTEN = 0, 1, 2, 3
NORMALIZE_EXACT, NORMALIZE_PAPER = 0, 1
MAX_GEL_PATH_BYTES = 1024
MAX_LIGHTS = 16
MAX_LIGHT_NAME_BYTES = 63


def fn(restype, *argtypes):
    return C.CFUNCTYPE(restype, *argtypes)


class dlls_version(C.Structure):
    _fields_ = [("major", C.c_uint32), ("minor", C.c_uint32), ("patch", C.c_uint32)]


class dlls_plugin_entry(C.Structure):
    _fields_ = [("abi_version", dlls_version), ("plugin_id", C.c_char_p),
                ("plugin_version", C.c_char_p), ("init", fn(result)), ("deinit", fn(None)),
                ("get_interface", fn(C.c_void_p, C.c_char_p))]


class dlls_rect_d(C.Structure):
    _fields_ = [("x", C.c_double), ("y", C.c_double), ("width", C.c_double),
                ("height", C.c_double)]


class dlls_rect_i(C.Structure):
    _fields_ = [("x0", C.c_int32), ("y0", C.c_int32), ("x1", C.c_int32), ("y1", C.c_int32)]


class dlls_image_view(C.Structure):
    _fields_ = [("pixels", C.c_void_p), ("row_bytes", C.c_int64), ("width", C.c_int32),
                ("height", C.c_int32), ("format", C.c_uint32), ("reserved", C.c_uint32)]


progress_fn = fn(C.c_uint32, C.c_void_p, C.c_double)


class dlls_core_v1(C.Structure):
    _fields_ = [("instance_create", fn(result, C.c_void_p, C.POINTER(instance))),
                ("instance_destroy", fn(None, instance)),
                ("last_error", fn(C.c_uint64, instance, C.c_char_p, C.c_uint64)),
                ("result_name", fn(C.c_char_p, result))]


def _value(v):
    if isinstance(v, C.Structure):
        return tuple(getattr(v, name) for name, _ in v._fields_)
    if isinstance(v, C.Array):
        return tuple(v)
    return v


class _Fields(C.Structure):
    """A struct a user fills: a readable repr, and a misspelt field is an AttributeError
    naming the nearest (ctypes would otherwise keep it as a new, unread attribute)."""

    def __setattr__(self, name, value):
        names = [n for n, _ in self._fields_]
        if not name.startswith("_") and name not in names:
            near = difflib.get_close_matches(name, names, 1)
            raise AttributeError("%s has no field %r%s" % (
                type(self).__name__, name, " (did you mean %r?)" % near[0] if near else ""))
        super().__setattr__(name, value)

    def __repr__(self):
        return "%s(%s)" % (type(self).__name__, ", ".join(
            "%s=%r" % (n, _value(getattr(self, n))) for n, _ in self._fields_
            if n != "struct_size"))


class dlls_light_params(_Fields):
    _fields_ = [("struct_size", C.c_uint32), ("normalization", C.c_uint32),
                ("texture_rect", dlls_rect_d), ("shadow_dir", C.c_double * 2),
                ("alpha_s", C.c_double), ("blur_a", C.c_double), ("blur_b", C.c_double),
                ("blur_angle_deg", C.c_double), ("alpha_e", C.c_double),
                ("gel_height", C.c_double), ("intensity", C.c_double), ("ambient", C.c_double)]


class dlls_light_derived(_Fields):
    _fields_ = [("struct_size", C.c_uint32), ("flags", C.c_uint32),
                ("omega_l", C.c_double * 3), ("shadow_dir", C.c_double * 2),
                ("tan_theta", C.c_double), ("gel_height", C.c_double),
                ("gel_center", C.c_double * 3), ("gel_size", C.c_double * 2),
                ("emitter_center", C.c_double * 3), ("emitter_semi_axes", C.c_double * 2),
                ("emitter_angle_deg", C.c_double), ("z_e", C.c_double),
                ("L_e_paper", C.c_double), ("L_e_exact", C.c_double),
                ("center_irradiance_paper", C.c_double), ("normalization_factor", C.c_double)]


class dlls_light_v1(C.Structure):
    _fields_ = [
        ("params_default", fn(result, instance, C.POINTER(dlls_light_params))),
        ("validate", fn(result, instance, C.POINTER(dlls_light_params))),
        ("derive", fn(result, instance, C.POINTER(dlls_light_params),
                      C.POINTER(dlls_light_derived))),
        ("alpha_s_from_shadow_length", fn(result, instance, C.c_double, C.c_double,
                                          C.POINTER(C.c_double))),
        ("shadow_length_from_alpha_s", fn(result, instance, C.c_double, C.c_double,
                                          C.POINTER(C.c_double))),
        ("evaluate_ray", C.c_void_p)]  # not bound here


class dlls_height_override(C.Structure):
    _fields_ = [("id", C.c_char_p), ("height", C.c_double), ("elevation", C.c_double)]


class dlls_profile_override(C.Structure):
    _fields_ = [("id", C.c_char_p), ("profile", C.c_char_p)]


class dlls_scene_desc(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("override_count", C.c_uint32),
                ("svg_data", C.c_void_p), ("svg_size", C.c_uint64), ("base_dir", C.c_char_p),
                ("overrides", C.POINTER(dlls_height_override)),
                ("allowed_dirs", C.POINTER(C.c_char_p)), ("allowed_count", C.c_uint32),
                ("reserved", C.c_uint32),
                ("profiles", C.POINTER(dlls_profile_override)), ("profile_count", C.c_uint32),
                ("reserved2", C.c_uint32)]


class dlls_scene_info(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("object_count", C.c_uint32),
                ("canvas", dlls_rect_d), ("tallest_top", C.c_double),
                ("auto_gel_height", C.c_double), ("px_per_unit", C.c_double)]


class dlls_object_info(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("reserved", C.c_uint32), ("id", C.c_char * 256),
                ("height", C.c_double), ("elevation", C.c_double), ("opacity", C.c_double),
                ("bounds", dlls_rect_d), ("top", C.c_double), ("profile", C.c_char * 64)]


class dlls_scene_v1(C.Structure):
    _fields_ = [("create", fn(result, instance, C.POINTER(dlls_scene_desc), C.POINTER(scene))),
                ("destroy", fn(None, scene)),
                ("get_info", fn(result, instance, scene, C.POINTER(dlls_scene_info))),
                ("get_object", fn(result, instance, scene, C.c_uint32,
                                  C.POINTER(dlls_object_info)))]


class dlls_gel_v2(C.Structure):
    _fields_ = [("load_file", fn(result, instance, C.c_char_p, C.POINTER(gel))),
                ("create", fn(result, instance, C.POINTER(dlls_image_view), C.POINTER(gel))),
                ("destroy", fn(None, gel)),
                ("load_stored", fn(result, instance, C.c_char_p, C.c_char_p,
                                   C.POINTER(C.c_char_p), C.c_uint32, C.POINTER(gel)))]


class dlls_gel_v3(C.Structure):
    _fields_ = dlls_gel_v2._fields_ + [
        ("load_embedded", fn(result, instance, C.c_char_p, C.c_uint64, C.c_char_p,
                             C.POINTER(gel)))]


class dlls_render_request(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("quality", C.c_uint32),
                ("origin", C.c_double * 2), ("scale", C.c_double), ("window", dlls_rect_i),
                ("samples", C.c_uint32), ("threads", C.c_uint32), ("seed", C.c_uint64),
                ("composite_mode", C.c_uint32), ("reserved", C.c_uint32),
                ("progress", progress_fn), ("progress_user", C.c_void_p),
                ("irradiance", C.POINTER(dlls_image_view)),
                ("composite", C.POINTER(dlls_image_view))]


class dlls_work_counters(C.Structure):
    _fields_ = [(name, C.c_uint64) for name in (
        "tiles_shaded", "tiles_skipped", "shadow_tiles", "hard_passes", "shadow_sweeps",
        "shadow_rays", "penumbra_pixels", "penumbra_samples", "rasterizations",
        "gel_filterings", "blur_filterings")]


class dlls_render_stats(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("samples", C.c_uint32), ("pixels", C.c_uint64),
                ("gel_height", C.c_double), ("pass", C.c_uint32), ("hard_passes", C.c_uint32),
                ("penumbra_samples", C.c_uint32), ("converged", bool32),
                ("estimated_error", C.c_double), ("work", dlls_work_counters)]


_render_args = (instance, scene, C.POINTER(dlls_light_params), gel,
                C.POINTER(dlls_render_request), C.POINTER(dlls_render_stats))


class dlls_render_v1(C.Structure):
    _fields_ = [("render", fn(result, *_render_args))]


class dlls_progressive_v1(C.Structure):
    _fields_ = [("accumulator_create", fn(result, instance, C.POINTER(accumulator))),
                ("accumulator_destroy", fn(None, accumulator)),
                ("render_pass", fn(result, instance, accumulator, *_render_args[1:]))]


class dlls_image_io_v1(C.Structure):
    _fields_ = [("write", fn(result, instance, C.c_char_p, C.POINTER(dlls_image_view)))]


class dlls_image_write_options(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("bits_per_channel", C.c_uint32),
                ("dots_per_inch", C.c_double)]


class dlls_image_io_v2(C.Structure):
    _fields_ = [("write", fn(result, instance, C.c_char_p, C.POINTER(dlls_image_view))),
                ("write_with", fn(result, instance, C.c_char_p, C.POINTER(dlls_image_view),
                                  C.POINTER(dlls_image_write_options)))]


class dlls_stored_light(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("reserved", C.c_uint32),
                ("params", dlls_light_params), ("gel", C.c_char * MAX_GEL_PATH_BYTES)]


class dlls_document_v1(C.Structure):
    _fields_ = [
        ("light_to_json", fn(result, instance, C.POINTER(dlls_stored_light), C.c_char_p,
                             C.c_size_t, C.POINTER(C.c_size_t))),
        ("light_from_json", fn(result, instance, C.c_char_p, C.c_size_t,
                               C.POINTER(dlls_stored_light))),
        ("svg_read_light", fn(result, instance, C.c_char_p, C.c_size_t,
                              C.POINTER(dlls_stored_light), C.POINTER(bool32))),
        ("svg_write_light", fn(result, instance, C.c_char_p, C.c_size_t,
                               C.POINTER(dlls_stored_light), C.c_char_p, C.c_size_t,
                               C.POINTER(C.c_size_t)))]


class dlls_set_light(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("reserved", C.c_uint32),
                ("params", dlls_light_params), ("gel", gel), ("color", C.c_double * 3),
                ("name", C.c_char_p), ("gel_rotation_deg", C.c_double),
                ("no_shadow_ids", C.POINTER(C.c_char_p)), ("no_light_ids", C.POINTER(C.c_char_p)),
                ("no_shadow_count", C.c_uint32), ("no_light_count", C.c_uint32)]


class dlls_light_set(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("count", C.c_uint32),
                ("lights", C.POINTER(dlls_set_light)), ("ambient", C.c_double * 3)]


_render_set_args = (instance, scene, C.POINTER(dlls_light_set), C.POINTER(dlls_render_request),
                    C.POINTER(dlls_render_stats))


class dlls_render_v2(C.Structure):
    _fields_ = [("render", fn(result, *_render_set_args))]


class dlls_progressive_v2(C.Structure):
    _fields_ = [("accumulator_create", fn(result, instance, C.POINTER(accumulator))),
                ("accumulator_destroy", fn(None, accumulator)),
                ("render_pass", fn(result, instance, accumulator, *_render_set_args[1:]))]


class dlls_stored_set_light(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("reserved", C.c_uint32),
                ("params", dlls_light_params), ("color", C.c_double * 3),
                ("gel_rotation_deg", C.c_double),
                ("name", C.c_char * (MAX_LIGHT_NAME_BYTES + 1)),
                ("gel", C.c_char * MAX_GEL_PATH_BYTES)]


class dlls_stored_light_set(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("count", C.c_uint32),
                ("ambient", C.c_double * 3), ("lights", dlls_stored_set_light * MAX_LIGHTS)]


class dlls_document_v2(C.Structure):
    _fields_ = [
        ("light_set_to_json", fn(result, instance, C.POINTER(dlls_stored_light_set), C.c_char_p,
                                 C.c_size_t, C.POINTER(C.c_size_t))),
        ("light_set_from_json", fn(result, instance, C.c_char_p, C.c_size_t,
                                   C.POINTER(dlls_stored_light_set))),
        ("svg_read_lights", fn(result, instance, C.c_char_p, C.c_size_t,
                               C.POINTER(dlls_stored_light_set), C.POINTER(bool32))),
        ("svg_write_lights", fn(result, instance, C.c_char_p, C.c_size_t,
                                C.POINTER(dlls_stored_light_set), C.c_char_p, C.c_size_t,
                                C.POINTER(C.c_size_t)))]


# Every struct the layout test checks against the headers.
# 1.7: the light's parameters described.
FIELD_MIN_EXCLUSIVE, FIELD_MAX_EXCLUSIVE, FIELD_ZERO_IS_AUTOMATIC, FIELD_CHOICE = 1, 2, 4, 8
FIELD_IN_PARAMS, FIELD_JSON_SINGLE, FIELD_JSON_SET = 16, 32, 64


class dlls_light_field_info(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("flags", C.c_uint32), ("name", C.c_char_p),
                ("unit", C.c_char_p), ("domain", C.c_char_p), ("summary", C.c_char_p),
                ("json_key", C.c_char_p), ("choices", C.c_char_p), ("json_index", C.c_int32),
                ("reserved", C.c_uint32), ("minimum", C.c_double), ("maximum", C.c_double),
                ("default_value", C.c_double)]


class dlls_light_fields_v1(C.Structure):
    _fields_ = [("count", fn(result, instance, C.POINTER(C.c_uint32))),
                ("info", fn(result, instance, C.c_uint32, C.POINTER(dlls_light_field_info)))]


STRUCTS = [dlls_version, dlls_plugin_entry, dlls_rect_d, dlls_rect_i, dlls_image_view,
           dlls_core_v1, dlls_light_params, dlls_light_derived, dlls_light_v1,
           dlls_height_override, dlls_scene_desc, dlls_scene_info, dlls_object_info,
           dlls_scene_v1, dlls_gel_v2, dlls_gel_v3, dlls_render_request, dlls_work_counters,
           dlls_render_stats, dlls_render_v1, dlls_progressive_v1, dlls_image_io_v1,
           dlls_image_write_options, dlls_image_io_v2, dlls_stored_light, dlls_document_v1,
           dlls_set_light, dlls_light_set, dlls_render_v2, dlls_progressive_v2,
           dlls_stored_set_light, dlls_stored_light_set, dlls_document_v2,
           dlls_light_field_info, dlls_light_fields_v1]
