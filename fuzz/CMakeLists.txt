# Fuzz targets over the public C ABI. Each builds twice over: as a corpus-replay program that
# ctest runs in every build (the committed corpora and past findings, on each change), and,
# with -DDLLS_FUZZ=ON under clang, as a libFuzzer binary (fuzz/run.sh runs them).
set(DLLS_FUZZ_TARGETS scene light_json svg_metadata gel render_params light_set)

foreach(name ${DLLS_FUZZ_TARGETS})
    add_executable(dlls_replay_${name} fuzz_${name}.cpp replay_main.cpp)
    target_link_libraries(dlls_replay_${name} PRIVATE dlls::sdk)
    target_compile_definitions(dlls_replay_${name} PRIVATE DLLS_PLUGIN_PATH="$<TARGET_FILE:dlls>")
    add_dependencies(dlls_replay_${name} dlls)
    add_test(NAME fuzz.replay_${name}
             COMMAND dlls_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/findings/${name})
    if(DLLS_FUZZ)
        add_executable(dlls_fuzz_${name} fuzz_${name}.cpp)
        target_link_libraries(dlls_fuzz_${name} PRIVATE dlls::sdk)
        target_compile_definitions(dlls_fuzz_${name} PRIVATE DLLS_PLUGIN_PATH="$<TARGET_FILE:dlls>")
        target_compile_options(dlls_fuzz_${name} PRIVATE -fsanitize=fuzzer)
        target_link_options(dlls_fuzz_${name} PRIVATE -fsanitize=fuzzer)
        add_dependencies(dlls_fuzz_${name} dlls)
    endif()
endforeach()
