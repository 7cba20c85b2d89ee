# Shared target settings, and the functions that make a chapter from its folder.

add_library(water_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(water_warnings INTERFACE
        -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
        -Wold-style-cast -Woverloaded-virtual -Wnull-dereference
        $<$<BOOL:${WATER_WARNINGS_AS_ERRORS}>:-Werror>)
elseif(MSVC)
    target_compile_options(water_warnings INTERFACE /W4 $<$<BOOL:${WATER_WARNINGS_AS_ERRORS}>:/WX>)
endif()

# water_add_lesson(<NN> [BUILDS_ON <MM>] [MATH <files>...] [GL <files>...])
# A chapter's lesson as two libraries, each standing on the previous chapter's:
#   lesson<NN>_math  its pure C++ (no GL: the unit tests link it), on lesson<MM>_math and
#                    water_core;
#   lesson<NN>       its classes that own passes and textures, on lesson<NN>_math, lesson<MM>
#                    and the run loop (water_app).
# Either list may be empty. Called from chapters/<NN>_<name>/CMakeLists.txt.
function(water_add_lesson number)
    cmake_parse_arguments(L "" "BUILDS_ON" "MATH;GL" ${ARGN})
    set(math lesson${number}_math)
    set(lesson lesson${number})
    if(L_MATH)
        add_library(${math} STATIC ${L_MATH})
        target_link_libraries(${math} PRIVATE water_warnings)
        set(scope PUBLIC)
    else()
        add_library(${math} INTERFACE)
        set(scope INTERFACE)
    endif()
    target_link_libraries(${math} ${scope} water_core)
    if(L_BUILDS_ON)
        target_link_libraries(${math} ${scope} lesson${L_BUILDS_ON}_math)
    endif()
    if(L_GL)
        add_library(${lesson} STATIC ${L_GL})
        target_link_libraries(${lesson} PRIVATE water_warnings)
        set(scope PUBLIC)
    else()
        add_library(${lesson} INTERFACE)
        set(scope INTERFACE)
    endif()
    target_link_libraries(${lesson} ${scope} ${math} water_app)
    if(L_BUILDS_ON)
        target_link_libraries(${lesson} ${scope} lesson${L_BUILDS_ON})
    endif()
endfunction()

# water_add_chapter(<NN>_<name>) builds main.cpp of the current chapter folder into
# bin/ch<NN>_<name>, linked with lesson<NN>. In the browser build: bin/ch<NN>_<name>.js with
# the shaders packaged beside it (.data), and its page bin/ch<NN>.html.
function(water_add_chapter folder)
    string(SUBSTRING ${folder} 0 2 number)
    set(target ch${folder})
    add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
    target_link_libraries(${target} PRIVATE lesson${number} water_warnings)
    if(EMSCRIPTEN)
        water_web_chapter(${target} ${number})
    endif()
    set_property(GLOBAL APPEND PROPERTY WATER_CHAPTERS ${folder})
endfunction()

# The browser's chapter: a .js (Debian's emcc 3.1.6 crashes making its own .html) and the page
# made from web/chapter.html.in. The shader folder, and nothing else, is packaged as /shaders.
function(water_web_chapter target number)
    set_target_properties(${target} PROPERTIES SUFFIX .js
                                               CXX_LINKER_LAUNCHER "${WATER_WEB_LINKER_LAUNCHER}")
    file(GLOB_RECURSE shaders CONFIGURE_DEPENDS ${WATER_SHADER_DIR}/*)
    target_link_options(${target} PRIVATE
        --preload-file ${WATER_SHADER_DIR}@${WATER_RUN_SHADER_DIR}
        -sALLOW_MEMORY_GROWTH=1
        -sEXIT_RUNTIME=0
        -sEXPORTED_RUNTIME_METHODS=ccall)
    set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${shaders})
    set(WATER_PAGE_SCRIPT ${target}.js)
    set(WATER_PAGE_PROGRAM ${target})
    set(WATER_PAGE_TITLE "Chapter ${number}")
    configure_file(${PROJECT_SOURCE_DIR}/web/chapter.html.in
                   ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/ch${number}.html @ONLY)
    configure_file(${PROJECT_SOURCE_DIR}/web/panel.js ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/panel.js
                   COPYONLY)
endfunction()
