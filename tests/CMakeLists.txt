include(GoogleTest)

# Unit tests of the C++ core (linked statically, no ABI involved).
add_executable(dlls_unit_tests
    unit/cache_keys_test.cpp
    unit/document_units_test.cpp
    unit/edit_test.cpp
    unit/exact_shadow_test.cpp
    unit/fast_paths_test.cpp
    unit/field_shadow_test.cpp
    unit/cache_identity_test.cpp
    unit/color_test.cpp
    unit/gel_test.cpp
    unit/light_geometry_test.cpp
    unit/light_params_test.cpp
    unit/normalization_test.cpp
    unit/object_batches_test.cpp
    unit/parsed_batches_test.cpp
    unit/printable_test.cpp
    unit/occluder_index_test.cpp
    unit/quadrature_test.cpp
    unit/ray_batch_test.cpp
    unit/render_test.cpp
    unit/sampler_test.cpp
    unit/relief_test.cpp
    unit/scene_test.cpp
    unit/svg_safety_test.cpp
)
target_link_libraries(dlls_unit_tests PRIVATE dlls_core GTest::gtest_main PkgConfig::OIIO PkgConfig::RSVG PkgConfig::PNG glm::glm)
target_compile_options(dlls_unit_tests PRIVATE ${DLLS_WARNINGS})
gtest_discover_tests(dlls_unit_tests DISCOVERY_TIMEOUT 60)

# ABI tests: the real module through dlopen, as a host would load it.
add_executable(dlls_abi_tests
    abi/abi_test.cpp
    abi/edit_abi_test.cpp
    abi/extremes_abi_test.cpp
    abi/image_stream_test.cpp
    abi/gel_rotation_abi_test.cpp
    abi/light_fields_abi_test.cpp
    abi/light_masks_abi_test.cpp
    abi/light_set_abi_test.cpp
    abi/relief_abi_test.cpp
    abi/transmission_abi_test.cpp
    abi/loader_test.cpp
    abi/progressive_abi_test.cpp
    abi/render_abi_test.cpp
    abi/result_codes_test.cpp
)
target_link_libraries(dlls_abi_tests PRIVATE dlls::sdk GTest::gtest_main Threads::Threads
    nlohmann_json::nlohmann_json)
target_compile_definitions(dlls_abi_tests PRIVATE
    DLLS_PLUGIN_PATH="$<TARGET_FILE:dlls>"
    DLLS_BAD_VERSION_PLUGIN_PATH="$<TARGET_FILE:dlls_bad_version>")
target_compile_options(dlls_abi_tests PRIVATE ${DLLS_WARNINGS})
add_dependencies(dlls_abi_tests dlls dlls_bad_version)
gtest_discover_tests(dlls_abi_tests DISCOVERY_TIMEOUT 60)

# What a buffer render loads (not OpenImageIO): its own executable, linking nothing that would.
add_executable(dlls_lazy_codecs_tests abi/lazy_codecs_test.cpp)
target_link_libraries(dlls_lazy_codecs_tests PRIVATE dlls::sdk GTest::gtest_main Threads::Threads)
target_compile_definitions(dlls_lazy_codecs_tests PRIVATE DLLS_PLUGIN_PATH="$<TARGET_FILE:dlls>"
    DLLS_CODECS_PATH="$<TARGET_FILE:dlls_codecs>")
target_compile_options(dlls_lazy_codecs_tests PRIVATE ${DLLS_WARNINGS})
add_dependencies(dlls_lazy_codecs_tests dlls dlls_codecs)
gtest_discover_tests(dlls_lazy_codecs_tests DISCOVERY_TIMEOUT 60)

# A module that claims ABI 99: hosts must refuse it before calling anything.
add_library(dlls_bad_version MODULE abi/bad_version_plugin.c)
target_link_libraries(dlls_bad_version PRIVATE dlls::sdk)
target_compile_definitions(dlls_bad_version PRIVATE DLLS_BUILDING_PLUGIN)
set_target_properties(dlls_bad_version PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# A host written in C99 against the public headers, compiled -pedantic -Werror.
add_executable(dlls_c_host_test abi/c_host_test.c)
target_link_libraries(dlls_c_host_test PRIVATE dlls::sdk m)
set_target_properties(dlls_c_host_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(dlls_c_host_test PRIVATE -std=c99 -pedantic -Wall -Wextra -Werror)
add_dependencies(dlls_c_host_test dlls)
add_test(NAME abi.c_host COMMAND dlls_c_host_test $<TARGET_FILE:dlls>)
# The SDK's example host (sdk/examples), strict C99, finding the plugin by dlls_loader.h's search.
add_executable(dlls_example_render_png ${PROJECT_SOURCE_DIR}/sdk/examples/render_png.c)
target_link_libraries(dlls_example_render_png PRIVATE dlls::sdk)
set_target_properties(dlls_example_render_png PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF)
target_compile_options(dlls_example_render_png PRIVATE -pedantic -Wall -Wextra -Werror)
add_dependencies(dlls_example_render_png dlls)
add_test(NAME abi.example_render_png
    COMMAND ${CMAKE_COMMAND} -DEXAMPLE=$<TARGET_FILE:dlls_example_render_png>
            -DSCENE=${PROJECT_SOURCE_DIR}/samples/still-life/scene.svg
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/example-render.png
            -P ${CMAKE_CURRENT_SOURCE_DIR}/abi/run_example.cmake)
set_tests_properties(abi.example_render_png PROPERTIES
    ENVIRONMENT "DLLS_PLUGIN_PATH=$<TARGET_FILE_DIR:dlls>")
# Under UBSan the module needs the sanitizer's C++ runtime, which only a C++ link brings.
if(CMAKE_C_FLAGS MATCHES "-fsanitize")
    set_target_properties(dlls_c_host_test dlls_example_render_png PROPERTIES LINKER_LANGUAGE CXX)
endif()

# Every public header compiles alone, -pedantic -Werror: the C headers (and the Cairo helper)
# as C99, C11, C17, C++17 and C++20; the C++ wrappers as C++17 and C++20.
file(GLOB DLLS_C_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/sdk/include
     ${PROJECT_SOURCE_DIR}/sdk/include/dlls/*.h ${PROJECT_SOURCE_DIR}/sdk/include/dlls/cairo/*.h)
file(GLOB DLLS_CPP_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/sdk/include
     ${PROJECT_SOURCE_DIR}/sdk/include/dlls/cpp/*.hpp)
set(DLLS_HEADER_TARGETS "")
foreach(standard c99 c11 c17 cxx17 cxx20)
    string(REGEX MATCH "[0-9]+" number ${standard})
    set(lang c)
    set(headers ${DLLS_C_HEADERS})
    if(standard MATCHES "^cxx")
        set(lang cpp)
        list(APPEND headers ${DLLS_CPP_HEADERS})
    endif()
    set(sources "")
    foreach(header ${headers})
        string(MAKE_C_IDENTIFIER ${header} id)
        set(src ${CMAKE_CURRENT_BINARY_DIR}/headers_${standard}/${id}.${lang})
        file(WRITE ${src} "#include <${header}>\nint ${id}_compiles;\n")
        list(APPEND sources ${src})
    endforeach()
    # Not part of `all`: the ctest below is what compiles them, so a broken header fails a
    # named test.
    add_library(dlls_headers_${standard} OBJECT EXCLUDE_FROM_ALL ${sources})
    target_link_libraries(dlls_headers_${standard} PRIVATE dlls::sdk PkgConfig::CAIRO)
    if(lang STREQUAL "c")
        set_target_properties(dlls_headers_${standard} PROPERTIES C_STANDARD ${number}
                              C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    else()
        set_target_properties(dlls_headers_${standard} PROPERTIES CXX_STANDARD ${number}
                              CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    endif()
    target_compile_options(dlls_headers_${standard} PRIVATE -pedantic -Wall -Wextra -Werror)
    list(APPEND DLLS_HEADER_TARGETS dlls_headers_${standard})
endforeach()
add_custom_target(dlls_header_compile DEPENDS ${DLLS_HEADER_TARGETS})
add_test(NAME abi.headers_compile_as_c99_c11_c17_cxx17_cxx20
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target dlls_header_compile)

# The public structs' sizes and offsets, frozen (_Static_assert, C11).
add_executable(dlls_struct_layout abi/struct_layout.c)
target_link_libraries(dlls_struct_layout PRIVATE dlls::sdk)
set_target_properties(dlls_struct_layout PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(dlls_struct_layout PRIVATE -pedantic -Wall -Wextra -Werror)
add_test(NAME abi.struct_layout COMMAND dlls_struct_layout)

# Hidden visibility: the module exports exactly one symbol, dlls_entry.
add_test(NAME abi.exported_symbols
    COMMAND ${CMAKE_COMMAND} -DMODULE=$<TARGET_FILE:dlls> -DNM=${CMAKE_NM}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_exports.cmake)

# Every interface function carries a thread-safety tag from dlls_platform.h's vocabulary.
add_test(NAME abi.thread_safety_tags
         COMMAND ${CMAKE_COMMAND} -DHEADER_DIR=${PROJECT_SOURCE_DIR}/sdk/include/dlls
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_thread_tags.cmake)

# The Cairo overlay helper in sdk/ (header-only C): draws what the overlay says.
add_executable(dlls_overlay_cairo_test abi/overlay_cairo_test.c)
target_link_libraries(dlls_overlay_cairo_test PRIVATE dlls::sdk PkgConfig::CAIRO m)
set_target_properties(dlls_overlay_cairo_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(dlls_overlay_cairo_test PRIVATE -std=c99 -pedantic -Wall -Wextra -Werror)
add_test(NAME abi.overlay_cairo_helper COMMAND dlls_overlay_cairo_test)

# Debian's python3 (numpy, and inkex for the Inkscape extension, come from Debian packages,
# not from a pyenv or venv that may shadow it).
find_program(DLLS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DLLS_PYTHON)
    find_program(DLLS_PYTHON python3 REQUIRED)
endif()

# The documentation as a reader meets it: links that lead somewhere, a README that is a front
# page, nothing pointing outside the repository, and tables that are what their CSVs give.
add_test(NAME docs.links_front_page_self_contained
    COMMAND ${DLLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR} -v)
add_test(NAME docs.tables_are_their_csvs
    COMMAND ${DLLS_PYTHON} ${PROJECT_SOURCE_DIR}/bench/doc_tables.py --check)
# The plugin's rooms point down, in the order docs/layout.md gives.
add_test(NAME layout.rooms_point_down
    COMMAND ${DLLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_rooms.py ${PROJECT_SOURCE_DIR})
# The API reference builds from the headers without a warning (Doxygen: .ci/install-deps).
if(NOT TARGET dlls-api-docs)
    message(FATAL_ERROR "the tests build the API reference: doxygen is needed (.ci/install-deps)")
endif()
add_test(NAME docs.api_reference_builds_without_warnings
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target dlls-api-docs)

# The installed SDK from another project: find_package(dlls) and pkg-config, hosts in C and C++.
add_test(NAME sdk.installed_tree_find_package_and_pkg_config
    COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/downstream
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/downstream
            -DC_HOST=${CMAKE_CURRENT_SOURCE_DIR}/abi/c_host_test.c -DPYTHON=${DLLS_PYTHON}
            -DDOC=${PROJECT_SOURCE_DIR}/docs/sdk.md
            -DSCENE=${PROJECT_SOURCE_DIR}/samples/still-life/scene.svg
            -DRUN_EXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/abi/run_example.cmake
            -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
set_tests_properties(sdk.installed_tree_find_package_and_pkg_config PROPERTIES TIMEOUT 300)

# What needs the demo host (absent with -DDLLS_BUILD_DEMO=OFF).
if(TARGET dlls-demo)
    # The command-line contract of dlls-demo.
    add_executable(dlls_cli_tests cli/cli_test.cpp)
    target_link_libraries(dlls_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::OIIO)
    target_compile_definitions(dlls_cli_tests PRIVATE DLLS_DEMO_PATH="$<TARGET_FILE:dlls-demo>" DLLS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_options(dlls_cli_tests PRIVATE ${DLLS_WARNINGS})
    add_dependencies(dlls_cli_tests dlls-demo dlls)
    gtest_discover_tests(dlls_cli_tests DISCOVERY_TIMEOUT 60)

    # The benchmark tool runs and writes what docs/performance.md documents (numbers are not asserted).
    add_test(NAME bench.quick_smoke
        COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:dlls-bench> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench-smoke
                -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_smoke.cmake)

    # dlls-demo edit under Xvfb, driven by xdotool (real X events), checked by screenshots.
    add_executable(dlls_editor_tests editor/editor_test.cpp)
    target_link_libraries(dlls_editor_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::OIIO)
    target_compile_definitions(dlls_editor_tests PRIVATE DLLS_DEMO_PATH="$<TARGET_FILE:dlls-demo>")
    target_compile_options(dlls_editor_tests PRIVATE ${DLLS_WARNINGS})
    add_dependencies(dlls_editor_tests dlls-demo dlls)
    add_test(NAME editor.xvfb_drag_save_screenshot COMMAND dlls_editor_tests)
    set_tests_properties(editor.xvfb_drag_save_screenshot PROPERTIES TIMEOUT 300)
endif()

# The SDK and plugin alone configure (no GTK, CLI11 or GoogleTest asked for): what a packager
# building only the module does.
add_test(NAME build.configures_without_demo_and_tests
    COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/plugin-only
            -DDLLS_BUILD_DEMO=OFF -DDLLS_BUILD_TESTS=OFF)

# The Python binding (sdk/python).
add_test(NAME python.struct_layout_matches_the_headers
    COMMAND ${DLLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_layout.py)
add_test(NAME python.binding
    COMMAND ${DLLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_binding.py -v)
add_test(NAME python.light_table_crosses_the_boundary
    COMMAND ${DLLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_light_table.py -v)
set_tests_properties(python.light_table_crosses_the_boundary PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/sdk/python;DLLS_PLUGIN=$<TARGET_FILE:dlls>;DLLS_DEMO=$<TARGET_FILE:dlls-demo>;DLLS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
set_tests_properties(python.struct_layout_matches_the_headers python.binding PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/sdk/python;DLLS_PLUGIN=$<TARGET_FILE:dlls>;DLLS_SAMPLES=${PROJECT_SOURCE_DIR}/samples;DLLS_SDK_INCLUDE=${PROJECT_SOURCE_DIR}/sdk/include;CC=${CMAKE_C_COMPILER}")

# The Inkscape extension (hosts/inkscape): headless through Inkscape's own inkex, and inside
# Inkscape under Xvfb (Debian's inkscape package ships both).
set(DLLS_INKEX_DIR /usr/share/inkscape/extensions)
add_test(NAME inkscape.extension_through_inkex
    COMMAND ${DLLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/inkscape/test_extension.py -v)
set_tests_properties(inkscape.extension_through_inkex PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${DLLS_INKEX_DIR};DLLS_PLUGIN=$<TARGET_FILE:dlls>;DLLS_DEMO=$<TARGET_FILE:dlls-demo>;DLLS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
find_program(DLLS_INKSCAPE inkscape)
if(DLLS_INKSCAPE)
    add_test(NAME inkscape.inside_inkscape_under_xvfb
        COMMAND ${DLLS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/inkscape/test_inside_inkscape.py -v)
    set_tests_properties(inkscape.inside_inkscape_under_xvfb PROPERTIES TIMEOUT 300
        ENVIRONMENT "DLLS_PLUGIN=$<TARGET_FILE:dlls>;DLLS_DEMO=$<TARGET_FILE:dlls-demo>;DLLS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
