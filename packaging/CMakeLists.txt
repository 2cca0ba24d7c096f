# The installed SDK as other projects find it: a CMake package (find_package(dlls CONFIG) ->
# dlls::sdk, versioned by the ABI) and a pkg-config file, both relocatable.
include(CMakePackageConfigHelpers)

# The ABI version, read from the header that defines it (one source of truth).
file(STRINGS ${PROJECT_SOURCE_DIR}/sdk/include/dlls/dlls_version.h DLLS_VERSION_LINES
     REGEX "^#define DLLS_ABI_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(part MAJOR MINOR PATCH)
    string(REGEX REPLACE ".*DLLS_ABI_VERSION_${part} ([0-9]+)u.*" "\\1" DLLS_ABI_${part}
           "${DLLS_VERSION_LINES}")
endforeach()
set(DLLS_ABI_VERSION ${DLLS_ABI_MAJOR}.${DLLS_ABI_MINOR}.${DLLS_ABI_PATCH})

set(DLLS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/dlls)
install(EXPORT dllsTargets NAMESPACE dlls:: DESTINATION ${DLLS_CMAKE_DIR} COMPONENT sdk)
configure_package_config_file(dllsConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dllsConfig.cmake
    INSTALL_DESTINATION ${DLLS_CMAKE_DIR}
    PATH_VARS DLLS_PLUGIN_INSTALL_DIR)
# A host built for 1.M works with any 1.N plugin (dlls_version.h): same major.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dllsConfigVersion.cmake
    VERSION ${DLLS_ABI_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dllsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/dllsConfigVersion.cmake
        DESTINATION ${DLLS_CMAKE_DIR} COMPONENT sdk)

file(RELATIVE_PATH DLLS_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_DATADIR}/pkgconfig
     ${CMAKE_INSTALL_PREFIX})
configure_file(dlls.pc.in ${CMAKE_CURRENT_BINARY_DIR}/dlls.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dlls.pc
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig COMPONENT sdk)

# The plugin folder as a header, written when the SDK is installed (the prefix is known only
# then): what a pkg-config host's loader reads (dlls.pc's DLLS_HAVE_PLUGIN_DIR_H).
install(CODE "set(DLLS_INSTALLED_PLUGIN_DIR \"\${CMAKE_INSTALL_PREFIX}/${DLLS_PLUGIN_INSTALL_DIR}\")
configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/dlls_plugin_dir.h.in\"
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}/dlls/dlls_plugin_dir.h\" @ONLY)"
    COMPONENT sdk)
