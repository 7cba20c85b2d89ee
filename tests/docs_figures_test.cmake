# The drawn figures in docs/images (tools/docs_figures.cpp) are what the tool draws today: it
# writes them again into WORK, and each must equal the committed file byte for byte.
# -DTOOL=docs_figures -DDOCS=docs/images -DWORK=folder
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${TOOL}" "${WORK}" RESULT_VARIABLE status OUTPUT_VARIABLE out)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "docs_figures failed (${status}): ${out}")
endif()
file(GLOB drawn RELATIVE "${WORK}" "${WORK}/*.svg")
list(LENGTH drawn count)
if(count LESS 2)
    message(FATAL_ERROR "docs_figures drew ${count} figures, expected at least 2")
endif()
foreach(name IN LISTS drawn)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/${name}" "${DOCS}/${name}"
        RESULT_VARIABLE differ)
    if(NOT differ EQUAL 0)
        message(FATAL_ERROR "docs/images/${name} is not what tools/docs_figures draws today: "
            "run scripts/render-docs.sh (or build/bin/docs_figures docs/images) and commit it")
    endif()
endforeach()
message(STATUS "${count} drawn figures are current")
