# The C++ core: a static library the module and the unit tests share. It knows nothing of the
# ABI.
add_library(dlls_core STATIC
    src/composite/composite.cpp
    src/core/deep_stack.cpp
    src/core/error.cpp
    src/core/parallel.cpp
    src/core/printable.cpp
    src/core/require.cpp
    src/edit/gestures.cpp
    src/edit/handles.cpp
    src/document/light_document.cpp
    src/document/svg_profiles.cpp
    src/document/svg_light_metadata.cpp
    src/image/color.cpp
    src/image/gel.cpp
    src/image/image_file.cpp
    src/image/pixel_pack.cpp
    src/image/tiled_image_file.cpp
    src/image/image_codecs.cpp
    src/io/image_header.cpp
    src/image/png_file.c
    src/io/confined_file.cpp
    src/io/temporary_file.cpp
    src/light/light.cpp
    src/light/light_fields.cpp
    src/light/light_params.cpp
    src/light/light_set_rules.cpp
    src/light/normalization.cpp
    src/pipeline/scene_pipeline.cpp
    src/render/unshadowed/gel_filter.cpp
    src/render/unshadowed/geometry_field.cpp
    src/render/shadows/field_shadow_pass.cpp
    src/render/shadows/hard_shadows.cpp
    src/render/shadows/occluder_field.cpp
    src/render/shadows/radial_field_pass.cpp
    src/render/sampling/irradiance.cpp
    src/render/light_set.cpp
    src/render/levels/reference_level.cpp
    src/render/levels/quality_levels.cpp
    src/render/levels/draft_level.cpp
    src/render/levels/preview_level.cpp
    src/render/levels/final_level.cpp
    src/render/state/render_state.cpp
    src/render/scene_caches.cpp
    src/render/scene_render.cpp
    src/render/sampling/penumbra_sampler.cpp
    src/render/state/composition.cpp
    src/render/state/ratio_writer.cpp
    src/render/state/progressive_scheduler.cpp
    src/render/shadows/shadow_layer.cpp
    src/render/shadows/shadow_sweep.cpp
    src/render/shadows/radial_sweep.cpp
    src/render/unshadowed/unshadowed_image.cpp
    src/scene/edge_cells.cpp
    src/scene/packed_edge_cells.cpp
    src/scene/occluder_index.cpp
    src/scene/height_profile.cpp
    src/scene/occluder_relief.cpp
    src/scene/occluders.cpp
    src/scene/relief.cpp
    src/scene/parsed_batches.cpp
    src/scene/scene.cpp
    src/scene/svg_object_batches.cpp
    src/scene/svg_objects.cpp
    src/svg/svg_safety.cpp
    src/svg/svg_xml.cpp
)
target_include_directories(dlls_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Public: what the core's own headers include (Cairo, libxml2). The rest is the core's business.
# No OpenImageIO: image files other than PNG go through the codecs module below, loaded when
# first needed (image/image_codecs.h).
target_link_libraries(dlls_core
    PUBLIC Threads::Threads PkgConfig::CAIRO PkgConfig::LIBXML2 ${CMAKE_DL_LIBS}
    PRIVATE glm::glm PkgConfig::PNG PkgConfig::RSVG nlohmann_json::nlohmann_json)
target_compile_options(dlls_core PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${DLLS_WARNINGS}>)
set_target_properties(dlls_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The image codecs module (JPEG, EXR, TIFF through OpenImageIO), loaded beside the module or
# executable that holds the core. Whatever links the core needs it built.
add_library(dlls_codecs MODULE src/codecs/oiio_codecs.cpp)
target_include_directories(dlls_codecs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dlls_codecs PRIVATE PkgConfig::OIIO)
target_compile_options(dlls_codecs PRIVATE ${DLLS_WARNINGS})
set_target_properties(dlls_codecs PROPERTIES
    PREFIX "lib" OUTPUT_NAME "dlls-codecs"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(dlls_codecs PRIVATE -Wl,--exclude-libs,ALL)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    target_link_options(dlls_codecs PRIVATE -Wl,-z,defs)
endif()
add_dependencies(dlls_core dlls_codecs)

# The plugin module: the thin ABI layer over the core. One exported symbol: dlls_entry.
add_library(dlls MODULE
    src/abi/core_api.cpp
    src/abi/document_api.cpp
    src/abi/edit_api.cpp
    src/abi/entry.cpp
    src/abi/handles.cpp
    src/abi/image_io_api.cpp
    src/abi/image_stream_api.cpp
    src/abi/light_api.cpp
    src/abi/light_fields_api.cpp
    src/abi/light_convert.cpp
    src/abi/light_set_convert.cpp
    src/abi/profile_convert.cpp
    src/abi/render_api.cpp
    src/abi/scene_api.cpp
)
target_link_libraries(dlls PRIVATE dlls_core dlls::sdk)
target_compile_definitions(dlls PRIVATE DLLS_BUILDING_PLUGIN DLLS_PLUGIN_VERSION="${PROJECT_VERSION}")
target_compile_options(dlls PRIVATE ${DLLS_WARNINGS})
set_target_properties(dlls PROPERTIES
    PREFIX "lib" OUTPUT_NAME "dlls"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# nodelete: librsvg registers GObject types that cannot be unregistered; a host's dlclose and
# reload of the plugin would otherwise re-register them and abort the process.
target_link_options(dlls PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map
    -Wl,--exclude-libs,ALL
    -Wl,-z,nodelete)
# No undefined symbols, except in sanitizer builds (the runtime lives in the executable).
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    target_link_options(dlls PRIVATE -Wl,-z,defs)
endif()
set_property(TARGET dlls APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

install(TARGETS dlls dlls_codecs LIBRARY DESTINATION ${DLLS_PLUGIN_INSTALL_DIR} COMPONENT plugin)
