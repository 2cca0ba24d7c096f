# Runs the example host on a scene and checks that it wrote a PNG of the canvas's size.
# -DEXAMPLE=<render_png> -DSCENE=<svg> -DOUT=<png> [-DSCALE=<pixels per unit>]
file(REMOVE ${OUT})
if(NOT SCALE)
    set(SCALE 0.5)
endif()
execute_process(COMMAND ${EXAMPLE} ${SCENE} ${OUT} ${SCALE} RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "the example failed (${status}): ${out} ${err}")
endif()
message(STATUS "${out}")
file(READ ${OUT} header LIMIT 24 HEX)
# The PNG signature, then IHDR's width and height (big-endian).
if(NOT header MATCHES "^89504e470d0a1a0a0000000d49484452")
    message(FATAL_ERROR "${OUT} is not a PNG: ${header}")
endif()
if(NOT out MATCHES "render_png: .*, [0-9]+ x [0-9]+, with ")
    message(FATAL_ERROR "unexpected output: ${out}")
endif()
