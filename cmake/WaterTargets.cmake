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
# bin/ch<NN>_<name>, linked with lesson<NN>.
function(water_add_chapter folder)
    string(SUBSTRING ${folder} 0 2 number)
    set(target ch${folder})
    add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
    target_link_libraries(${target} PRIVATE lesson${number} water_warnings)
    set_property(GLOBAL APPEND PROPERTY WATER_CHAPTERS ${folder})
endfunction()
