# The contract: headers only. A host needs nothing else but libc and dlopen.
add_library(dlls_sdk INTERFACE)
add_library(dlls::sdk ALIAS dlls_sdk)
target_include_directories(dlls_sdk INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dlls_sdk INTERFACE ${CMAKE_DL_LIBS})
