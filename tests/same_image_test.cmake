# Renders the same arguments twice and requires the two PNG files to be identical, byte for
# byte (the course promises: same arguments, machine and driver give the same image).
# -DCHAPTER=exe -DARGS=list -DOUTPUT=prefix
foreach(run 1 2)
    file(REMOVE "${OUTPUT}_${run}.png")
    execute_process(COMMAND "${CHAPTER}" ${ARGS} --screenshot "${OUTPUT}_${run}.png"
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "run ${run} failed (exit ${result}):\n${out}${err}")
    endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUTPUT}_1.png" "${OUTPUT}_2.png"
    RESULT_VARIABLE different)
if(different)
    message(FATAL_ERROR "two runs with the same arguments gave different images")
endif()
message("the two images are identical")
