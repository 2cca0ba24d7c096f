# The C++ core: a static library the module and the unit tests share. It knows nothing of the
# ABI.
add_library(dlls_core STATIC
    src/core/error.cpp
    src/light/light.cpp
    src/light/light_params.cpp
    src/light/normalization.cpp
)
target_include_directories(dlls_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dlls_core PUBLIC glm::glm Threads::Threads)
target_compile_options(dlls_core PRIVATE ${DLLS_WARNINGS})
set_target_properties(dlls_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The plugin module: the thin ABI layer over the core. One exported symbol: dlls_entry.
add_library(dlls MODULE
    src/abi/core_api.cpp
    src/abi/entry.cpp
    src/abi/handles.cpp
    src/abi/light_api.cpp
    src/abi/light_convert.cpp
)
target_link_libraries(dlls PRIVATE dlls_core dlls::sdk)
target_compile_definitions(dlls PRIVATE DLLS_BUILDING_PLUGIN DLLS_PLUGIN_VERSION="${PROJECT_VERSION}")
target_compile_options(dlls PRIVATE ${DLLS_WARNINGS})
set_target_properties(dlls PROPERTIES
    PREFIX "lib" OUTPUT_NAME "dlls"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(dlls PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map
    -Wl,--exclude-libs,ALL -Wl,-z,defs)
set_property(TARGET dlls APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
