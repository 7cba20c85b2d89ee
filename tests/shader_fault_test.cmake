# Runs a chapter on a copy of the shaders with one file broken or removed, and checks that it
# fails with status 1 and a message that names the file (and the line).
# -DCHAPTER=exe -DSHADERS=dir -DWORK=dir -DFILE=relative/path -DMODE=missing|broken
# -DEXPECT_OUTPUT=regex
file(REMOVE_RECURSE "${WORK}")
file(COPY "${SHADERS}/" DESTINATION "${WORK}")
if(MODE STREQUAL "missing")
    file(REMOVE "${WORK}/${FILE}")
elseif(MODE STREQUAL "broken")
    # Line 3 of the file becomes a statement that cannot compile.
    file(STRINGS "${WORK}/${FILE}" lines)
    list(INSERT lines 2 "this is not GLSL;")
    list(JOIN lines "\n" text)
    file(WRITE "${WORK}/${FILE}" "${text}\n")
endif()
execute_process(COMMAND "${CHAPTER}" --headless --size 64x36 --shaders "${WORK}"
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
message("exit ${result}; output:\n${all}")
if(NOT result EQUAL 1)
    message(FATAL_ERROR "expected exit status 1, got ${result}")
endif()
if(NOT all MATCHES "${EXPECT_OUTPUT}")
    message(FATAL_ERROR "the output does not match: ${EXPECT_OUTPUT}")
endif()
