# The example host against the installed SDK:
#   cmake -S <prefix>/share/dlls/examples -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build
cmake_minimum_required(VERSION 3.22)
project(dlls_example C)
find_package(dlls 1.5 CONFIG REQUIRED)
add_executable(render_png render_png.c)
target_link_libraries(render_png PRIVATE dlls::sdk)
set_target_properties(render_png PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
