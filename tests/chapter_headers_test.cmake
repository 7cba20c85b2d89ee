# scripts/chapter-diff.sh --check on a made-up tree of chapters with faulty headers: each fault
# must be named, and a good header in the same tree must not be. (The real chapters are checked
# by the test "cli: chapter headers name files that exist".)
# -DSCRIPT=chapter-diff.sh -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
file(WRITE "${WORK}/chapters/01_first/main.cpp"
    "// Chapter 01 - First\n//\n// New in this chapter: everything.\n\nint main() {}\n")
file(WRITE "${WORK}/chapters/01_first/CMakeLists.txt" "water_add_lesson(01 MATH a.cpp)\n")
file(WRITE "${WORK}/chapters/02_second/main.cpp"
    "// Chapter 02 - Second\n//\n// Builds on: chapter 01 (the first).\n"
    "// New in this chapter: present.cpp (here), a file\n"
    "// that is not there (nosuch.cpp), water.frag.\n"
    "// Chapter 01's code is in elsewhere.cpp.\n\nint main() {}\n")
file(WRITE "${WORK}/chapters/02_second/CMakeLists.txt" "water_add_lesson(02 BUILDS_ON 01)\n")
file(WRITE "${WORK}/chapters/02_second/present.cpp" "")
file(WRITE "${WORK}/shaders/02_second/water.frag" "")
# Builds on the wrong chapter, in its header and in its build.
file(WRITE "${WORK}/chapters/03_third/main.cpp"
    "// Chapter 03 - Third\n// Builds on: chapter 01.\n\nint main() {}\n")
file(WRITE "${WORK}/chapters/03_third/CMakeLists.txt" "water_add_lesson(03 BUILDS_ON 01)\n")
# No "Builds on", and a main.cpp that deletes the one before it (33 lines) to write its own.
set(lines "")
foreach(i RANGE 1 31)
    string(APPEND lines "int third${i} = ${i};\n")
endforeach()
file(APPEND "${WORK}/chapters/03_third/main.cpp" "${lines}")
file(WRITE "${WORK}/chapters/04_fourth/main.cpp" "// Chapter 04 - Fourth\n\nint main() {}\n")
file(WRITE "${WORK}/chapters/04_fourth/CMakeLists.txt" "water_add_lesson(04 BUILDS_ON 03)\n")

set(ENV{CHAPTER_DIFF_ROOT} "${WORK}")
execute_process(COMMAND "${SCRIPT}" --check RESULT_VARIABLE result OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
set(all "${out}${err}")
message("exit ${result}:\n${all}")
if(NOT result EQUAL 1)
    message(FATAL_ERROR "expected exit status 1 for faulty headers, got ${result}")
endif()
foreach(expected
        "chapters/02_second/main.cpp: 'New in this chapter:' names chapters/02_second/nosuch.cpp, which does not exist"
        "chapters/03_third/main.cpp: says 'Builds on: chapter 01', but the chapter before it is 02"
        "chapters/03_third/CMakeLists.txt: its lesson library builds on '01', not on chapter 02"
        "chapters/04_fourth/main.cpp: expected one header sentence 'Builds on: chapter 03 ...', found 0"
        "chapters/04_fourth/main.cpp: removes 33 lines of chapters/03_third/main.cpp (at most 30)"
        "5 fault")
    string(FIND "${all}" "${expected}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "missing: ${expected}")
    endif()
endforeach()
# The sentence ends at its full stop: the next line's file is not part of it; present files, a
# bare shader name in the chapter's own folder and the first chapter pass.
foreach(unexpected "elsewhere.cpp" "present.cpp, which" "water.frag, which" "01_first/main.cpp:")
    string(FIND "${all}" "${unexpected}" at)
    if(NOT at EQUAL -1)
        message(FATAL_ERROR "wrongly reported: ${unexpected}")
    endif()
endforeach()
