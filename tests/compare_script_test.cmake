# scripts/compare.sh end to end, through the built chapters (SKIP_BUILD=1):
#  1. two chapters and a view give one image, two frames wide plus the label bar high, whose
#     halves equal each chapter's own headless render with the same arguments, byte for byte;
#  2. --difference of a chapter with itself reports zero difference, and of two chapters that
#     differ it does not (so the zero is not a summary that cannot move).
# -DSCRIPT=compare.sh -DBUILD=build dir -DTOOL=image_compose -DCH_A=exe -DCH_B=exe
# -DA=NN -DB=MM -DVIEW=name -DWORK=dir
set(ENV{SKIP_BUILD} 1)
set(ENV{WATER_BUILD_DIR} "${BUILD}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(frame --size 160x90 --time 2)
set(bar 24)  # kLabelBarHeight in common/core/image_compose.hpp

function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message("${out}${err}")
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "failed (exit ${result}): ${ARGN}")
    endif()
    set(out "${out}${err}" PARENT_SCOPE)
endfunction()

# 1. The halves are the chapters' own renders.
run("${SCRIPT}" ${A} ${B} --view ${VIEW} ${frame} -o "${WORK}/pair.png")
if(NOT out MATCHES "wrote ${WORK}/pair.png \\(320x114\\)")
    message(FATAL_ERROR "compare.sh did not say where the 320x114 image went")
endif()
run("${TOOL}" size "${WORK}/pair.png")
if(NOT out MATCHES "^320x114")
    message(FATAL_ERROR "expected 2 x 160 by ${bar} + 90 pixels")
endif()
run("${CH_A}" --headless --view ${VIEW} ${frame} --screenshot "${WORK}/a.png")
run("${CH_B}" --headless --view ${VIEW} ${frame} --screenshot "${WORK}/b.png")
run("${TOOL}" crop "${WORK}/pair.png" 0 ${bar} 160 90 "${WORK}/left.png")
run("${TOOL}" crop "${WORK}/pair.png" 160 ${bar} 160 90 "${WORK}/right.png")
foreach(half left right)
    if(half STREQUAL "left")
        set(own a)
    else()
        set(own b)
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/${half}.png"
            "${WORK}/${own}.png" RESULT_VARIABLE different)
    if(different)
        execute_process(COMMAND "${TOOL}" equal "${WORK}/${half}.png" "${WORK}/${own}.png")
        message(FATAL_ERROR "the ${half} half is not the chapter's own render")
    endif()
    message("the ${half} half equals ${own}.png byte for byte")
endforeach()

# 2. The difference summary.
run("${SCRIPT}" ${B} ${B} --difference ${frame} -o "${WORK}/same.png")
if(NOT out MATCHES "mean 0\\.000, max 0 \\(of 255\\), 0\\.00% of pixels changed by more than 8 levels \\(0\\.00% by any amount\\)")
    message(FATAL_ERROR "a chapter compared with itself must show no difference")
endif()
run("${TOOL}" size "${WORK}/same.png")
if(NOT out MATCHES "^480x114")
    message(FATAL_ERROR "--difference adds a third panel: expected 480x114")
endif()
run("${SCRIPT}" ${A} ${B} --view ${VIEW} --difference ${frame} -o "${WORK}/differ.png")
if(NOT out MATCHES "mean [0-9.]+, max [1-9][0-9]* \\(of 255\\), [0-9.]+% of pixels changed by more than 8 levels"
   OR out MATCHES "mean 0\\.000")
    message(FATAL_ERROR "two different chapters must show a difference")
endif()
# The threshold counts fewer pixels than "any amount" (rounding); at 0 the two shares agree.
string(REGEX MATCH "([0-9.]+)% of pixels changed by more than 8 levels \\(([0-9.]+)% by any" m "${out}")
if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 GREATER CMAKE_MATCH_2)
    message(FATAL_ERROR "more pixels over 8 levels (${CMAKE_MATCH_1}%) than changed at all (${CMAKE_MATCH_2}%)")
endif()
run("${SCRIPT}" ${A} ${B} --view ${VIEW} --difference --threshold 0 ${frame} -o "${WORK}/differ0.png")
string(REGEX MATCH "([0-9.]+)% of pixels changed by more than 0 levels \\(([0-9.]+)% by any" m "${out}")
if(NOT m OR NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_2)
    message(FATAL_ERROR "--threshold 0 counts every changed pixel: ${out}")
endif()
