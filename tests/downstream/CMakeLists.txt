# A project outside this tree that uses the *installed* SDK, as a host's build would.
cmake_minimum_required(VERSION 3.22)
project(dlls_downstream C CXX)
find_package(dlls 1.5 CONFIG REQUIRED)
# The C host of the ABI tests, against the installed headers; the plugin comes from the package.
add_executable(downstream_c_host ${DLLS_C_HOST_SOURCE})
target_link_libraries(downstream_c_host PRIVATE dlls::sdk m)
set_target_properties(downstream_c_host PROPERTIES C_STANDARD 99)
# A C++ host that finds the plugin by the loader's search (DLLS_PLUGIN_DIR from the package).
add_executable(downstream_cpp_host cpp_host.cpp)
target_link_libraries(downstream_cpp_host PRIVATE dlls::sdk)
set_target_properties(downstream_cpp_host PROPERTIES CXX_STANDARD 17)
file(WRITE ${CMAKE_BINARY_DIR}/plugin.txt "${dlls_PLUGIN}")
