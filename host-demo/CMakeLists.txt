# dlls-demo: a host that loads libdlls only through the public C ABI (sdk/), like any host.
# The option parsing and plugin lookup, shared with dlls-bench.
add_library(dlls_demo_options STATIC cli_numbers.cpp light_help.cpp light_options.cpp plugin_path.cpp)
target_include_directories(dlls_demo_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dlls_demo_options PUBLIC dlls::sdk CLI11::CLI11)
target_compile_options(dlls_demo_options PRIVATE ${DLLS_WARNINGS})

add_executable(dlls-demo
    main.cpp
    document_folders.cpp
    editor_loader.cpp
    file_io.cpp
    light_json.cpp
    render_command.cpp
    scene_light.cpp
    store_command.cpp
)
target_link_libraries(dlls-demo PRIVATE dlls_demo_options dlls::sdk CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(dlls-demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dlls-demo PRIVATE DLLS_DEMO_VERSION="${PROJECT_VERSION}")
target_compile_options(dlls-demo PRIVATE ${DLLS_WARNINGS})
add_dependencies(dlls-demo dlls dlls_demo_editor)

# The editor (GTK 3), loaded by `dlls-demo edit` only (editor/editor_module.h).
add_library(dlls_demo_editor MODULE
    editor/editor.cpp editor/editor_module.cpp editor/light_properties.cpp
    editor/profile_editor.cpp file_io.cpp
    light_json.cpp scene_light.cpp)
target_link_libraries(dlls_demo_editor PRIVATE dlls_demo_options dlls::sdk
    nlohmann_json::nlohmann_json PkgConfig::GTK3)
target_include_directories(dlls_demo_editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(dlls_demo_editor PRIVATE ${DLLS_WARNINGS})
set_target_properties(dlls_demo_editor PROPERTIES PREFIX "lib" OUTPUT_NAME "dlls-demo-editor"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS dlls_demo_editor LIBRARY DESTINATION ${DLLS_PLUGIN_INSTALL_DIR} COMPONENT demo)
# Installed beside the plugin's folder: <prefix>/bin finds <prefix>/lib/dlls/libdlls.so.
target_compile_definitions(dlls_demo_options PRIVATE
    DLLS_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/dlls")
install(TARGETS dlls-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT demo)
