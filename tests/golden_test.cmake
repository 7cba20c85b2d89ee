# Renders one chapter view and compares it with its reference image.
# -DCHAPTER=exe -DCOMPARE=image_compare -DARGS=list -DOUTPUT=png -DREFERENCE=png
get_filename_component(out_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
file(REMOVE "${OUTPUT}")
execute_process(COMMAND "${CHAPTER}" ${ARGS} --screenshot "${OUTPUT}"
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "rendering failed (exit ${result}):\n${out}${err}")
endif()
if(DEFINED ENV{WATER_UPDATE_GOLDEN})
    # scripts/update-golden.sh: the new image becomes the reference.
    file(COPY_FILE "${OUTPUT}" "${REFERENCE}")
    message("updated ${REFERENCE}")
    return()
endif()
if(NOT EXISTS "${REFERENCE}")
    message(FATAL_ERROR "no reference image ${REFERENCE}: run scripts/update-golden.sh")
endif()
execute_process(COMMAND "${COMPARE}" "${OUTPUT}" "${REFERENCE}"
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT result EQUAL 0)
    message(FATAL_ERROR "the image differs from its reference: compare ${OUTPUT} with ${REFERENCE}")
endif()
