# Compare mode of one chapter (--set compare=on), in every view it has. If the chapter declares
# lesson-off settings (the "lesson off:" line of --help), each view is rendered three times:
# split, with those settings as --set, and as it is; left of the divider and below the labels
# the split frame must equal the second render pixel for pixel, right of it the third
# (image_compose check-split). If it declares none, --help must say why (a reason of the
# chapter's own, not the run loop's default), and --set compare=on must be refused with status 2
# and that reason.
# -DCHAPTER=exe -DTOOL=image_compose -DARGS=list -DOUTPUT=prefix
execute_process(COMMAND "${CHAPTER}" --headless --help RESULT_VARIABLE result OUTPUT_VARIABLE help)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "--help failed (exit ${result})")
endif()
if(NOT help MATCHES "\nlesson off: ([^\n]+)")
    if(NOT help MATCHES "compare: no comparison in this chapter: ([^\n]+)")
        message(FATAL_ERROR "--help neither lists lesson-off settings nor says why there are none:\n${help}")
    endif()
    set(reason "${CMAKE_MATCH_1}")
    message("no comparison: ${reason}")
    if(reason STREQUAL "it declares no lesson-off settings")
        message(FATAL_ERROR "the chapter must declare ChapterInfo::lessonOff: the settings that "
            "turn its lesson off, or one line on why that is not meaningful")
    endif()
    execute_process(COMMAND "${CHAPTER}" ${ARGS} --set compare=on
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message("--set compare=on: exit ${result}: ${out}${err}")
    string(FIND "${out}${err}" "${reason}" found)
    if(NOT result EQUAL 2 OR found EQUAL -1)
        message(FATAL_ERROR "--set compare=on must exit 2 and give the reason: ${reason}")
    endif()
    return()
endif()
separate_arguments(settings UNIX_COMMAND "${CMAKE_MATCH_1}")
set(lesson_off "")
foreach(setting IN LISTS settings)
    list(APPEND lesson_off --set ${setting})
endforeach()
if(NOT help MATCHES "\nviews:([^\n]*)")
    message(FATAL_ERROR "--help names no views")
endif()
separate_arguments(views UNIX_COMMAND "${CMAKE_MATCH_1}")

get_filename_component(out_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
foreach(view IN LISTS views)
    set(prefix "${OUTPUT}_${view}")
    foreach(kind split off on)
        if(kind STREQUAL "split")
            set(extra --set compare=on)
        elseif(kind STREQUAL "off")
            set(extra ${lesson_off})
        else()
            set(extra "")
        endif()
        file(REMOVE "${prefix}_${kind}.png")
        execute_process(COMMAND "${CHAPTER}" ${ARGS} --view ${view} ${extra}
                --screenshot "${prefix}_${kind}.png"
            RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
        if(NOT result EQUAL 0)
            message(FATAL_ERROR "rendering ${view} ${kind} failed (exit ${result}):\n${out}${err}")
        endif()
    endforeach()
    execute_process(COMMAND "${TOOL}" check-split "${prefix}_split.png" "${prefix}_off.png"
            "${prefix}_on.png"
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message("${view}:\n${out}${err}")
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "the split frame of view ${view} is not the two renders it is made of")
    endif()
endforeach()
