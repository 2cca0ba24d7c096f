# dlls-demo: a host that loads libdlls only through the public C ABI (sdk/), like any host.
add_executable(dlls-demo
    main.cpp
    cli_numbers.cpp
    light_json.cpp
    light_options.cpp
    plugin_path.cpp
    render_command.cpp
)
target_link_libraries(dlls-demo PRIVATE dlls::sdk CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(dlls-demo PRIVATE ${DLLS_WARNINGS})
add_dependencies(dlls-demo dlls)
