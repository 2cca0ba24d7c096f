/* struct_layout.c: the public structs' sizes and field offsets on LP64 targets, frozen. A
 * change here is an ABI break: a shipped layout never changes (dlls_version.h); new fields go
 * at the end of a struct_size-versioned struct, and interface tables only grow in a new id.
 * Compiling this file (C11) is the test. */
#include <dlls/dlls.h>
#include <dlls/dlls_document.h>
#include <dlls/dlls_edit.h>
#include <stddef.h>

#if defined(__LP64__) || defined(_LP64)
_Static_assert(sizeof(dlls_light_params) == 120, "dlls_light_params");
_Static_assert(offsetof(dlls_light_params, texture_rect) == 8, "dlls_light_params.texture_rect");
_Static_assert(offsetof(dlls_light_params, alpha_s) == 56, "dlls_light_params.alpha_s");
_Static_assert(offsetof(dlls_light_params, ambient) == 112, "dlls_light_params.ambient");
_Static_assert(sizeof(dlls_light_derived) == 192, "dlls_light_derived");
_Static_assert(sizeof(dlls_ray_eval) == 48, "dlls_ray_eval");
_Static_assert(sizeof(dlls_scene_desc) == 72, "dlls_scene_desc");
_Static_assert(offsetof(dlls_scene_desc, profiles) == 56, "dlls_scene_desc.profiles");
_Static_assert(offsetof(dlls_scene_desc, allowed_dirs) == 40, "dlls_scene_desc.allowed_dirs");
_Static_assert(offsetof(dlls_scene_desc, reserved) == 52, "dlls_scene_desc.reserved");
_Static_assert(offsetof(dlls_scene_desc, base_dir) == 24, "dlls_scene_desc.base_dir");
_Static_assert(sizeof(dlls_scene_info) == 64, "dlls_scene_info");
_Static_assert(offsetof(dlls_scene_info, px_per_unit) == 56, "dlls_scene_info.px_per_unit");
_Static_assert(sizeof(dlls_object_info) == 392, "dlls_object_info");
_Static_assert(offsetof(dlls_object_info, top) == 320, "dlls_object_info.top");
_Static_assert(offsetof(dlls_object_info, bounds) == 288, "dlls_object_info.bounds");
_Static_assert(sizeof(dlls_height_override) == 24, "dlls_height_override");
_Static_assert(sizeof(dlls_image_view) == 32, "dlls_image_view");
_Static_assert(offsetof(dlls_image_view, format) == 24, "dlls_image_view.format");
_Static_assert(offsetof(dlls_image_view, reserved) == 28, "dlls_image_view.reserved");
_Static_assert(sizeof(dlls_render_request) == 104, "dlls_render_request");
_Static_assert(offsetof(dlls_render_request, progress) == 72, "dlls_render_request.progress");
_Static_assert(offsetof(dlls_render_request, irradiance) == 88, "dlls_render_request.irradiance");
_Static_assert(offsetof(dlls_render_request, composite) == 96, "dlls_render_request.composite");
_Static_assert(sizeof(dlls_render_stats) == 136, "dlls_render_stats");
_Static_assert(offsetof(dlls_render_stats, work) == 48, "dlls_render_stats.work");
_Static_assert(sizeof(dlls_work_counters) == 88, "dlls_work_counters");
_Static_assert(sizeof(dlls_edit_options) == 72, "dlls_edit_options");
_Static_assert(offsetof(dlls_edit_options, max_alpha_e) == 64, "dlls_edit_options.max_alpha_e");
_Static_assert(sizeof(dlls_overlay) == 856, "dlls_overlay");
_Static_assert(sizeof(dlls_drag) == 264, "dlls_drag");
_Static_assert(offsetof(dlls_drag, options) == 128, "dlls_drag.options");
_Static_assert(offsetof(dlls_drag, pointer_start) == 248, "dlls_drag.pointer_start");
_Static_assert(sizeof(dlls_affine) == 48, "dlls_affine");
_Static_assert(sizeof(dlls_stored_light) == 1152, "dlls_stored_light");
_Static_assert(offsetof(dlls_stored_light, gel) == 128, "dlls_stored_light.gel");
_Static_assert(sizeof(dlls_host) == 40, "dlls_host");
_Static_assert(sizeof(dlls_plugin_entry) == 56, "dlls_plugin_entry");
_Static_assert(sizeof(dlls_version) == 12, "dlls_version");
_Static_assert(sizeof(dlls_rect_d) == 32, "dlls_rect_d");
_Static_assert(sizeof(dlls_rect_i) == 16, "dlls_rect_i");
_Static_assert(sizeof(dlls_core_v1) == 32, "dlls_core_v1");
_Static_assert(sizeof(dlls_light_v1) == 48, "dlls_light_v1");
_Static_assert(sizeof(dlls_scene_v1) == 32, "dlls_scene_v1");
_Static_assert(sizeof(dlls_gel_v1) == 24, "dlls_gel_v1");
_Static_assert(sizeof(dlls_gel_v2) == 32, "dlls_gel_v2");
_Static_assert(offsetof(dlls_gel_v2, load_stored) == 24, "dlls_gel_v2.load_stored");
_Static_assert(offsetof(dlls_gel_v3, load_embedded) == 32, "dlls_gel_v3.load_embedded");
_Static_assert(sizeof(dlls_image_write_options) == 16, "dlls_image_write_options");
_Static_assert(offsetof(dlls_image_write_options, dots_per_inch) == 8,
               "dlls_image_write_options.dots_per_inch");
_Static_assert(offsetof(dlls_image_io_v2, write_with) == 8, "dlls_image_io_v2.write_with");
_Static_assert(sizeof(dlls_render_v1) == 8, "dlls_render_v1");
_Static_assert(sizeof(dlls_progressive_v1) == 24, "dlls_progressive_v1");
_Static_assert(sizeof(dlls_image_io_v1) == 8, "dlls_image_io_v1");
_Static_assert(sizeof(dlls_image_stream_v1) == 24, "dlls_image_stream_v1");
_Static_assert(sizeof(dlls_edit_v1) == 48, "dlls_edit_v1");
_Static_assert(sizeof(dlls_document_v1) == 32, "dlls_document_v1");
/* 1.6: light sets. */
_Static_assert(sizeof(dlls_set_light) == 200, "dlls_set_light");
_Static_assert(offsetof(dlls_set_light, no_shadow_ids) == 176, "dlls_set_light.no_shadow_ids");
_Static_assert(offsetof(dlls_set_light, no_shadow_count) == 192,
               "dlls_set_light.no_shadow_count");
_Static_assert(offsetof(dlls_set_light, gel) == 128, "dlls_set_light.gel");
_Static_assert(offsetof(dlls_set_light, color) == 136, "dlls_set_light.color");
_Static_assert(offsetof(dlls_set_light, name) == 160, "dlls_set_light.name");
_Static_assert(offsetof(dlls_set_light, gel_rotation_deg) == 168,
               "dlls_set_light.gel_rotation_deg");
_Static_assert(sizeof(dlls_light_set) == 40, "dlls_light_set");
_Static_assert(offsetof(dlls_light_set, ambient) == 16, "dlls_light_set.ambient");
_Static_assert(sizeof(dlls_stored_set_light) == 1248, "dlls_stored_set_light");
_Static_assert(offsetof(dlls_stored_set_light, gel_rotation_deg) == 152,
               "dlls_stored_set_light.gel_rotation_deg");
_Static_assert(offsetof(dlls_stored_set_light, gel) == 224, "dlls_stored_set_light.gel");
_Static_assert(sizeof(dlls_stored_light_set) == 20000, "dlls_stored_light_set");
_Static_assert(sizeof(dlls_render_v2) == 8, "dlls_render_v2");
_Static_assert(sizeof(dlls_progressive_v2) == 24, "dlls_progressive_v2");
_Static_assert(sizeof(dlls_document_v2) == 32, "dlls_document_v2");
/* 1.7: the light's parameters described. */
_Static_assert(sizeof(dlls_light_field_info) == 88, "dlls_light_field_info");
_Static_assert(offsetof(dlls_light_field_info, choices) == 48, "dlls_light_field_info.choices");
_Static_assert(offsetof(dlls_light_field_info, json_index) == 56,
               "dlls_light_field_info.json_index");
_Static_assert(offsetof(dlls_light_field_info, minimum) == 64, "dlls_light_field_info.minimum");
_Static_assert(offsetof(dlls_light_field_info, default_value) == 80,
               "dlls_light_field_info.default_value");
_Static_assert(sizeof(dlls_light_fields_v1) == 16, "dlls_light_fields_v1");
#endif

int dlls_struct_layout_frozen(void) {
    return 0;
}
int main(void) {
    return dlls_struct_layout_frozen();
}
