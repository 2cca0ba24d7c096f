# dlls-bench: the speed-for-accuracy measurements (docs/performance.md). A host like any
# other: it loads libdlls through the public ABI only.
add_executable(dlls-bench main.cpp bench_scene.cpp many_lights_bench.cpp metrics.cpp relief_bench.cpp objects_bench.cpp peers.cpp plot.cpp
    process_bench.cpp)
target_link_libraries(dlls-bench PRIVATE dlls_demo_options dlls::sdk CLI11::CLI11
    PkgConfig::CAIRO PkgConfig::RSVG)
target_compile_definitions(dlls-bench PRIVATE DLLS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(dlls-bench PRIVATE ${DLLS_WARNINGS})
add_dependencies(dlls-bench dlls dlls-demo dlls-load-probe)

add_executable(dlls-load-probe load_probe.cpp)
target_link_libraries(dlls-load-probe PRIVATE dlls::sdk)
target_compile_options(dlls-load-probe PRIVATE ${DLLS_WARNINGS})
