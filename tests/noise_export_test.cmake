# Exports a noise volume from chapter 03 and checks it with the independent implementation in
# tests/tools/noise_oracle.py.   -DCHAPTER=exe -DPYTHON=python3 -DORACLE=script -DOUTPUT=file
file(REMOVE "${OUTPUT}")
execute_process(COMMAND "${CHAPTER}" --headless --frames 1 --size 64x36 --set noise.size=32
        --set noise.seed=7 --set noise.zoom=16 --export-noise "${OUTPUT}"
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT result EQUAL 0)
    message(FATAL_ERROR "the export failed (exit ${result})")
endif()
execute_process(COMMAND "${PYTHON}" "${ORACLE}" "${OUTPUT}" RESULT_VARIABLE result
    OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT result EQUAL 0)
    message(FATAL_ERROR "the exported volume differs from the independent implementation")
endif()
