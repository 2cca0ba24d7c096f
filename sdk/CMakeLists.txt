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
