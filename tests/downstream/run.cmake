# Installs the build tree into a fresh prefix, then builds and runs hosts against that prefix
# only: with find_package(dlls) (C and C++), with pkg-config (C), and the installed dlls-demo.
# -DBUILD=<build tree> -DWORK=<scratch folder> -DSOURCE=<this folder> -DC_HOST=<c_host_test.c>
# -DDOC=<docs/sdk.md> -DSCENE=<a sample scene> -DRUN_EXAMPLE=<tests/abi/run_example.cmake>
# [-DPYTHON=<python3>]
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
    endif()
    message(STATUS "${out}")
    set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
# Nothing of the build tree may leak in: the hosts see only the prefix.
set(ENV{DLLS_PLUGIN} "")
set(ENV{DLLS_PLUGIN_PATH} "")
run(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/cmake-host -DCMAKE_PREFIX_PATH=${prefix}
    -DDLLS_C_HOST_SOURCE=${C_HOST})
run(${CMAKE_COMMAND} --build ${WORK}/cmake-host)
file(READ ${WORK}/cmake-host/plugin.txt plugin)
if(NOT plugin MATCHES "^${prefix}/")
    message(FATAL_ERROR "the package's plugin ${plugin} is not in the prefix ${prefix}")
endif()
run(${WORK}/cmake-host/downstream_c_host ${plugin})
run(${WORK}/cmake-host/downstream_cpp_host)
if(NOT last_output MATCHES "ABI 1\\.")
    message(FATAL_ERROR "the C++ host did not report the ABI: ${last_output}")
endif()

# pkg-config: headers, the plugin's path, the version.
find_program(PKG_CONFIG pkg-config REQUIRED)
find_program(CC NAMES cc gcc REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/share/pkgconfig)
run(${PKG_CONFIG} --cflags dlls)
string(STRIP "${last_output}" cflags)
run(${PKG_CONFIG} --libs dlls)
string(STRIP "${last_output}" libs)
run(${PKG_CONFIG} --variable=plugin dlls)
string(STRIP "${last_output}" pc_plugin)
separate_arguments(cflags UNIX_COMMAND "${cflags}")
separate_arguments(libs UNIX_COMMAND "${libs}")
run(${CC} -std=c99 ${cflags} ${C_HOST} -o ${WORK}/pc_host ${libs} -lm)
run(${WORK}/pc_host ${pc_plugin})
run(${PKG_CONFIG} --modversion dlls)
if(NOT last_output MATCHES "^1\\.")
    message(FATAL_ERROR "pkg-config reports version ${last_output}")
endif()

# The installed example host, built with CMake and with pkg-config, finds the installed plugin
# with no environment variable (dlls_loader.h: the package's DLLS_PLUGIN_DIR, the installed
# dlls_plugin_dir.h) and renders a scene to a PNG.
run(${CMAKE_COMMAND} -S ${prefix}/share/dlls/examples -B ${WORK}/example -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK}/example)
run(${CC} -std=c99 -pedantic -Wall -Wextra -Werror ${cflags} ${prefix}/share/dlls/examples/render_png.c
    -o ${WORK}/pc_render_png ${libs})
foreach(example ${WORK}/example/render_png ${WORK}/pc_render_png)
    run(${CMAKE_COMMAND} -DEXAMPLE=${example} -DSCENE=${SCENE} -DOUT=${WORK}/example.png
        -P ${RUN_EXAMPLE})
    if(NOT last_output MATCHES "with ${prefix}/lib/dlls/libdlls.so")
        message(FATAL_ERROR "${example} did not use the installed plugin: ${last_output}")
    endif()
endforeach()

# The SDK page's code block after the comment `marker` (its text, as written there).
function(doc_block marker out)
    file(READ ${DOC} page)
    string(FIND "${page}" "<!-- ${marker}:" at)
    if(at LESS 0)
        message(FATAL_ERROR "no ${marker} block in ${DOC}")
    endif()
    string(SUBSTRING "${page}" ${at} -1 page)
    string(FIND "${page}" "```" begin)
    string(SUBSTRING "${page}" ${begin} -1 page)
    string(FIND "${page}" "\n" begin)
    math(EXPR begin "${begin} + 1")
    string(SUBSTRING "${page}" ${begin} -1 page)
    string(FIND "${page}" "\n```\n" end)
    math(EXPR end "${end} + 1")
    string(SUBSTRING "${page}" 0 ${end} block)
    set(${out} "${block}" PARENT_SCOPE)
endfunction()

# The SDK page's C host, as written there, compiled with pkg-config and run.
doc_block(doc-c-host snippet)
file(WRITE ${WORK}/doc_host.c "${snippet}")
run(${CC} -std=c99 -pedantic -Wall -Wextra -Werror ${cflags} ${WORK}/doc_host.c
    -o ${WORK}/doc_host ${libs})
run(${WORK}/doc_host)
if(NOT last_output MATCHES "^${prefix}/lib/dlls/libdlls.so: gel [0-9.]+ x [0-9.]+ at height")
    message(FATAL_ERROR "the SDK page's host printed: ${last_output}")
endif()

# The SDK page's fragments, as written there, inside hosts that give them what they name: the
# light's parameter table (C) and the interactive view's loop (C++).
doc_block(doc-c-fragment DOC_FRAGMENT)
configure_file(${SOURCE}/doc_fragment.c.in ${WORK}/doc_fragment.c @ONLY)
run(${CC} -std=c99 -pedantic -Wall -Wextra -Werror ${cflags} ${WORK}/doc_fragment.c
    -o ${WORK}/doc_fragment_c ${libs})
run(${WORK}/doc_fragment_c)
if(NOT last_output MATCHES "fields; row 6: alpha_s default 0.8 key alpha_s")
    message(FATAL_ERROR "the SDK page's C fragment printed: ${last_output}")
endif()
find_program(CXX NAMES c++ g++ REQUIRED)
doc_block(doc-cpp-fragment DOC_FRAGMENT)
configure_file(${SOURCE}/doc_fragment.cpp.in ${WORK}/doc_fragment.cpp @ONLY)
run(${CXX} -std=c++20 -Wall -Wextra -Werror ${cflags} ${WORK}/doc_fragment.cpp
    -o ${WORK}/doc_fragment_cpp ${libs})
execute_process(COMMAND ${WORK}/doc_fragment_cpp WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out MATCHES "^shown [0-9]+ frames")
    message(FATAL_ERROR "the SDK page's C++ fragment failed (${status}): ${out}${err}")
endif()

# The installed dlls-demo finds the installed plugin from its own folder.
if(EXISTS ${prefix}/bin/dlls-demo)
    run(${prefix}/bin/dlls-demo light --alpha-s 0.5 --json)
endif()

# The installed Python binding finds the installed plugin (relative to itself).
if(PYTHON)
    file(WRITE ${WORK}/binding.py "import sys\nsys.path.insert(0, '${prefix}/share/dlls/python')\n"
         "import dlls\nprint(dlls.Plugin().path)\n")
    run(${PYTHON} ${WORK}/binding.py)
    if(NOT last_output MATCHES "^${prefix}/")
        message(FATAL_ERROR "the installed binding loaded ${last_output}")
    endif()
endif()

# pip installs the binding into fresh virtual environments, without network: from the installed
# tree (which then finds the installed plugin by itself) and from the source tree (which finds
# it through pkg-config's dlls package).
if(PYTHON)
    foreach(from installed source)
        set(venv ${WORK}/venv-${from})
        run(${PYTHON} -m venv ${venv})
        if(from STREQUAL installed)
            set(package ${prefix}/share/dlls/python)
        else()
            set(package ${SOURCE}/../../sdk/python)
        endif()
        run(${venv}/bin/pip install --no-index --no-cache-dir ${package})
        set(ENV{PKG_CONFIG_PATH} ${prefix}/share/pkgconfig)
        # (A script: a semicolon in an argument would split it in CMake's lists.)
        file(WRITE ${WORK}/pip_check.py "import dlls\nprint(dlls.__version__, dlls.Plugin().path)\n")
        run(${venv}/bin/python ${WORK}/pip_check.py)
        if(NOT last_output MATCHES "^[0-9.]+ ${prefix}/lib/dlls/libdlls.so")
            message(FATAL_ERROR "pip-installed from the ${from} tree: ${last_output}")
        endif()
    endforeach()
    if(NOT EXISTS ${WORK}/venv-source/lib)
        message(FATAL_ERROR "no virtual environment")
    endif()
endif()

# The installed Inkscape extension installs itself with the installed binding and plugin.
set(ENV{INKSCAPE_EXTENSIONS_DIR} ${WORK}/inkscape-extensions)
run(bash ${prefix}/share/dlls/inkscape/install.sh)
file(READ ${WORK}/inkscape-extensions/dlls/python/dlls/_install.py install_py)
if(NOT install_py MATCHES "PLUGIN_DIR = \"${prefix}/lib/dlls\"")
    message(FATAL_ERROR "the extension was installed with ${install_py}")
endif()

# Without the plugin where the package said, the search fails naming every folder it tried.
file(RENAME ${prefix}/lib/dlls ${prefix}/lib/dlls-moved)
set(ENV{DLLS_PLUGIN_PATH} ${WORK}/nowhere)
execute_process(COMMAND ${WORK}/cmake-host/downstream_cpp_host RESULT_VARIABLE status
                ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "no libdlls.so in ${WORK}/nowhere, ${prefix}/lib/dlls"
   OR NOT err MATCHES "set DLLS_PLUGIN_PATH")
    message(FATAL_ERROR "a missing plugin gave status ${status}: ${err}")
endif()
message(STATUS "${err}")
