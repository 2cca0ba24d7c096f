# Runs dlls-bench --quick and checks what it writes: the CSV columns docs/performance.md documents, a row
# for every level, the drags and the write-limit probe, the progressive curve, the passes after
# gestures, both peers, the whole-process rows and the plugin's load time, the cost of 1, 2 and
# 4 lights, of coloured glass, of the number of raised objects, of shaped tops and their
# errors against closed forms, and PNG plots. Nothing is
# written outside OUT.
# Usage: cmake -DBENCH=... -DOUT=dir -P bench_smoke.cmake
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${BENCH} --quick --scenes still-life --csv ${OUT}/bench.csv
                        --regions-csv ${OUT}/regions.csv --plot ${OUT}/bench.png
                        --process-csv ${OUT}/process.csv --lights-csv ${OUT}/lights.csv
                        --glass-csv ${OUT}/glass.csv --objects-csv ${OUT}/objects.csv
                        --objects-plot ${OUT}/objects.png --relief-csv ${OUT}/relief.csv
                        --relief-error-csv ${OUT}/relief-error.csv
                RESULT_VARIABLE status ERROR_VARIABLE log)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "dlls-bench failed (${status}):\n${log}")
endif()
file(STRINGS ${OUT}/bench.csv lines)
list(GET lines 0 header)
if(NOT header STREQUAL "scene,method,quality,samples,width,height,ms_median,rel_rmse,p99_err")
    message(FATAL_ERROR "unexpected CSV header: ${header}")
endif()
foreach(needle "still-life,dlls,draft," "still-life,dlls,preview," "still-life,dlls,final,"
               "still-life,dlls-drag,preview," "still-life,dlls-progressive,pass-3,"
               "still-life,dlls-reference-spp,reference," "still-life,librsvg-art,"
               "still-life,librsvg-fespotlight," "still-life,dlls-gesture,rect-move,"
               "still-life,dlls-gesture,blur," "still-life,dlls-gesture,shadow,"
               "still-life,dlls-drag,draft," "still-life,dlls-drag-rect,draft,"
               "still-life,dlls-drag-blur,draft," "still-life,write-limit,"
               "still-life,process-dlls-demo,draft," "still-life,process-dlls-demo,final,"
               "-,plugin-load,")
    string(FIND "${lines}" "${needle}" at)
    if(at LESS 0)
        message(FATAL_ERROR "no '${needle}' row in the CSV")
    endif()
endforeach()
file(STRINGS ${OUT}/process.csv process)
list(GET process 0 header)
if(NOT header STREQUAL
   "scene,quality,width,height,dlls_ms,dlls_peak_mib,rsvg_ms,rsvg_peak_mib,ratio,bytes_per_pixel")
    message(FATAL_ERROR "unexpected process CSV header: ${header}")
endif()
foreach(needle "-,load," "still-life,draft,320,200," "still-life,preview,320,200,"
               "still-life,final,320,200,")
    string(FIND "${process}" "${needle}" at)
    if(at LESS 0)
        message(FATAL_ERROR "no '${needle}' row in the process CSV")
    endif()
endforeach()
file(STRINGS ${OUT}/lights.csv lights)
list(GET lights 0 header)
if(NOT header STREQUAL "scene,quality,lights,width,height,ms_median,ratio_to_one,ms_alone,ratio_to_alone")
    message(FATAL_ERROR "unexpected lights CSV header: ${header}")
endif()
foreach(needle "still-life,preview,1,320,200," "still-life,preview,4,320,200,"
               "still-life,final,2,320,200," "still-life,drag-preview,4,320,200,")
    string(FIND "${lights}" "${needle}" at)
    if(at LESS 0)
        message(FATAL_ERROR "no '${needle}' row in the lights CSV")
    endif()
endforeach()
file(STRINGS ${OUT}/glass.csv glass)
list(GET glass 0 header)
if(NOT header STREQUAL "scene,quality,width,height,ms_tinted,ms_grey,ratio")
    message(FATAL_ERROR "unexpected glass CSV header: ${header}")
endif()
foreach(needle "two-lights,preview," "two-lights,final," "two-lights,drag-preview,"
               "many-lights-tinted-256,final," "many-lights-tinted-vs-grey-glass-256,final,"
               "many-lights-regions-256,final,")
    string(FIND "${glass}" "${needle}" at)
    if(at LESS 0)
        message(FATAL_ERROR "no '${needle}' row in the glass CSV")
    endif()
endforeach()
file(STRINGS ${OUT}/objects.csv objects)
list(GET objects 0 header)
if(NOT header STREQUAL "kind,light,objects,quality,width,height,ms_median,ratio_to_one,process_ms,process_peak_mib,rsvg_ms,rsvg_peak_mib")
    message(FATAL_ERROR "unexpected objects CSV header: ${header}")
endif()
foreach(needle "city,sun,1,draft,320,200," "city,sun,100,final,320,200," "shapes,lamp,10,preview,"
               "shapes,sun,100,drag-preview,")
    string(FIND "${objects}" "${needle}" at)
    if(at LESS 0)
        message(FATAL_ERROR "no '${needle}' row in the objects CSV")
    endif()
endforeach()
file(STRINGS ${OUT}/relief.csv relief)
list(GET relief 0 header)
if(NOT header STREQUAL "scene,quality,composite,width,height,ms_profiled,ms_flat,ratio")
    message(FATAL_ERROR "unexpected relief CSV header: ${header}")
endif()
foreach(needle "blocks-64-dome,preview,canvas," "blocks-64-round,final,light-art,"
               "blocks-64-plane,final,canvas,")
    string(FIND "${relief}" "${needle}" at)
    if(at LESS 0)
        message(FATAL_ERROR "no '${needle}' row in the relief CSV")
    endif()
endforeach()
file(STRINGS ${OUT}/relief-error.csv errors)
list(GET errors 0 header)
if(NOT header STREQUAL "case,measure,quality,error,ms")
    message(FATAL_ERROR "unexpected relief error CSV header: ${header}")
endif()
foreach(needle "tilted plane under a sun,largest relative error of E on its top,draft,"
               "hemisphere under a small lamp,")
    string(FIND "${errors}" "${needle}" at)
    if(at LESS 0)
        message(FATAL_ERROR "no '${needle}' row in the relief error CSV")
    endif()
endforeach()
file(READ ${OUT}/objects.png magic LIMIT 8 HEX)
if(NOT magic STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "the objects plot is not a PNG")
endif()
file(READ ${OUT}/bench.png magic LIMIT 8 HEX)
if(NOT magic STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "the plot is not a PNG")
endif()
message(STATUS "dlls-bench --quick wrote ${OUT}/bench.csv and bench.png")
