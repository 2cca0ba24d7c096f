# dlls-demo: a host that loads libdlls only through the public C ABI (sdk/), like any host.
# The option parsing and plugin lookup, shared with dlls-bench.
add_library(dlls_demo_options STATIC cli_numbers.cpp light_options.cpp plugin_path.cpp)
target_include_directories(dlls_demo_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dlls_demo_options PUBLIC dlls::sdk CLI11::CLI11)
target_compile_options(dlls_demo_options PRIVATE ${DLLS_WARNINGS})

add_executable(dlls-demo
    main.cpp
    document_folders.cpp
    editor/editor.cpp
    file_io.cpp
    light_json.cpp
    render_command.cpp
    scene_light.cpp
    store_command.cpp
)
target_link_libraries(dlls-demo PRIVATE dlls_demo_options dlls::sdk CLI11::CLI11 nlohmann_json::nlohmann_json
    PkgConfig::GTK3)
target_include_directories(dlls-demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dlls-demo PRIVATE DLLS_DEMO_VERSION="${PROJECT_VERSION}")
target_compile_options(dlls-demo PRIVATE ${DLLS_WARNINGS})
add_dependencies(dlls-demo dlls)
# Installed beside the plugin's folder: <prefix>/bin finds <prefix>/lib/dlls/libdlls.so.
target_compile_definitions(dlls_demo_options PRIVATE
    DLLS_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/dlls")
install(TARGETS dlls-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT demo)
