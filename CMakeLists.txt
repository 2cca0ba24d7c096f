cmake_minimum_required(VERSION 3.22)
project(dlls VERSION 0.1.0 LANGUAGES C CXX)

# DLLS: Dual-Layer Light Source SDK.
#   sdk/        public C ABI headers + header-only C++ wrapper and loader (what hosts use)
#   plugin/     the libdlls MODULE (C ABI layer over a C++ core)
#   host-demo/  dlls-demo, a host that only uses sdk/
#   tests/      GoogleTest suites driven by ctest

option(DLLS_BUILD_TESTS "Build the test suite" ON)
option(DLLS_BUILD_DEMO "Build the dlls-demo host" ON)
option(DLLS_FUZZ "Build the libFuzzer targets (clang; see fuzz/run.sh)" OFF)
# Sanitizer builds: ifunc-dispatched AVX2 clones resolve before the runtimes start.
option(DLLS_NO_VECTOR_CLONES "Build hot loops for the baseline only (sanitizer builds)" OFF)
if(DLLS_NO_VECTOR_CLONES)
    add_compile_definitions(DLLS_NO_VECTOR_CLONES)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Executables and the plugin module land side by side: dlls-demo finds libdlls.so next to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(DLLS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

include(GNUInstallDirs)
# Where the plugin module is installed (hosts find it there: sdk/include/dlls/cpp/loader.hpp).
set(DLLS_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/dlls)

# What the plugin needs.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
# OpenImageIO through pkg-config: its CMake config names /usr/include/opencv4, absent here.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng16)
# What only the demo host and the bench need.
if(DLLS_BUILD_DEMO)
    find_package(CLI11 REQUIRED)
    pkg_check_modules(GTK3 REQUIRED IMPORTED_TARGET gtk+-3.0)  # dlls-demo edit
endif()

add_subdirectory(sdk)
add_subdirectory(plugin)
if(DLLS_BUILD_DEMO)
    add_subdirectory(host-demo)
    add_subdirectory(bench)
endif()
if(DLLS_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
    add_subdirectory(fuzz)
endif()
add_subdirectory(packaging)
