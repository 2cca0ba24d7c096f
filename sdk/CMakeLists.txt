# The contract: headers only. A host needs nothing else but libc and dlopen.
add_library(dlls_sdk INTERFACE)
add_library(dlls::sdk ALIAS dlls_sdk)
set_target_properties(dlls_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(dlls_sdk INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dlls_sdk INTERFACE ${CMAKE_DL_LIBS})

install(DIRECTORY include/dlls DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
# A complete host (load a scene, render, write a PNG), built by the downstream test both ways.
install(FILES examples/render_png.c examples/CMakeLists.txt
        DESTINATION ${CMAKE_INSTALL_DATADIR}/dlls/examples COMPONENT sdk)
install(TARGETS dlls_sdk EXPORT dllsTargets)

# The Python binding, with the plugin folder relative to it (the tree stays relocatable).
set(DLLS_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/dlls/python)
install(DIRECTORY python/dlls DESTINATION ${DLLS_PYTHON_INSTALL_DIR} COMPONENT python
        PATTERN __pycache__ EXCLUDE)
install(FILES python/pyproject.toml DESTINATION ${DLLS_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES python/_build/dlls_build.py DESTINATION ${DLLS_PYTHON_INSTALL_DIR}/_build
        COMPONENT python)
file(RELATIVE_PATH DLLS_PYTHON_TO_PLUGIN ${CMAKE_INSTALL_PREFIX}/${DLLS_PYTHON_INSTALL_DIR}/dlls
     ${CMAKE_INSTALL_PREFIX}/${DLLS_PLUGIN_INSTALL_DIR})
# Written at install time: the plugin folder relative to the package (the tree may move) and as
# installed (a copy pip-installs elsewhere; the prefix is known only then).
install(CODE "file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${DLLS_PYTHON_INSTALL_DIR}/dlls/_install.py\"
\"# Written by cmake --install: the plugin folder, relative to this package, and as installed.
PLUGIN_DIR = \\\"${DLLS_PYTHON_TO_PLUGIN}\\\"
PLUGIN_DIR_INSTALLED = \\\"\${CMAKE_INSTALL_PREFIX}/${DLLS_PLUGIN_INSTALL_DIR}\\\"
\")" COMPONENT python)

# The Inkscape extension; its install.sh puts it in a user's Inkscape, with the binding above.
install(FILES ${PROJECT_SOURCE_DIR}/hosts/inkscape/dlls_light.inx
              ${PROJECT_SOURCE_DIR}/hosts/inkscape/dlls_light.py
              ${PROJECT_SOURCE_DIR}/hosts/inkscape/dlls_progress.py
              ${PROJECT_SOURCE_DIR}/hosts/inkscape/dlls_height.inx
              ${PROJECT_SOURCE_DIR}/hosts/inkscape/dlls_height.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/dlls/inkscape COMPONENT inkscape)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/hosts/inkscape/install.sh
        DESTINATION ${CMAKE_INSTALL_DATADIR}/dlls/inkscape COMPONENT inkscape)

# The API reference, generated from the public headers (`cmake --build build --target
# dlls-api-docs`: build/sdk/api/html/index.html). A warning fails it; the test suite builds it.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
    set(DOXYGEN_PROJECT_NAME "DLLS SDK")
    set(DOXYGEN_PROJECT_NUMBER ${PROJECT_VERSION})
    set(DOXYGEN_PROJECT_BRIEF "the Dual-Layer Light Source: a lighting plugin's C ABI")
    set(DOXYGEN_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/api)
    set(DOXYGEN_OPTIMIZE_OUTPUT_FOR_C YES)
    set(DOXYGEN_JAVADOC_AUTOBRIEF YES)
    set(DOXYGEN_EXTRACT_ALL YES)
    set(DOXYGEN_EXTRACT_STATIC YES)
    set(DOXYGEN_FULL_PATH_NAMES YES)
    set(DOXYGEN_STRIP_FROM_PATH ${CMAKE_CURRENT_SOURCE_DIR}/include)
    set(DOXYGEN_STRIP_FROM_INC_PATH ${CMAKE_CURRENT_SOURCE_DIR}/include)
    set(DOXYGEN_MACRO_EXPANSION YES)
    set(DOXYGEN_PREDEFINED "DLLS_EXTERN_C_BEGIN=" "DLLS_EXTERN_C_END=")
    set(DOXYGEN_GENERATE_LATEX NO)
    set(DOXYGEN_MARKDOWN_SUPPORT NO)
    set(DOXYGEN_AUTOLINK_SUPPORT NO)
    set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)
    set(DOXYGEN_QUIET YES)
    doxygen_add_docs(dlls-api-docs ${CMAKE_CURRENT_SOURCE_DIR}/include/dlls
                     COMMENT "the API reference from the public headers")
endif()
