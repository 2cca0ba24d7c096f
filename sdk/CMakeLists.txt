# The contract: headers only. A host needs nothing else but libc and dlopen.
add_library(dlls_sdk INTERFACE)
add_library(dlls::sdk ALIAS dlls_sdk)
set_target_properties(dlls_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(dlls_sdk INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dlls_sdk INTERFACE ${CMAKE_DL_LIBS})

install(DIRECTORY include/dlls DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
install(TARGETS dlls_sdk EXPORT dllsTargets)
