# Tests. Labels: "unit" (pure C++, run anywhere), "gl" (need an OpenGL 3.3 context: a display
# or xvfb-run), "golden" (chapter images against tests/golden/), "cli" (command line).
include(Catch)

# Every test has a timeout, so that a regression that hangs (a window that never closes, a loop
# that never ends) fails in seconds, not when CI gives up: 60 s each, the longest (compare mode
# of a chapter: a dozen renders) 180 s. Debug and sanitizer builds run several times slower.
set(WATER_TEST_TIMEOUT 60)
set(WATER_LONG_TEST_TIMEOUT 180)
if(CMAKE_BUILD_TYPE STREQUAL "Debug" OR CMAKE_CXX_FLAGS MATCHES "sanitize")
    math(EXPR WATER_TEST_TIMEOUT "${WATER_TEST_TIMEOUT} * 5")
    math(EXPR WATER_LONG_TEST_TIMEOUT "${WATER_LONG_TEST_TIMEOUT} * 5")
endif()

# Pure unit tests of the math helpers in common/: no window, no GL.
add_executable(unit_tests
    main.cpp
    unit/test_camera.cpp
    unit/test_caustics.cpp
    unit/test_cli.cpp
    unit/test_cli_fuzz.cpp
    unit/test_fast_noise.cpp
    unit/test_color_space.cpp
    unit/test_floating.cpp
    unit/test_fog.cpp
    unit/test_frame_clock.cpp
    unit/test_half_float.cpp
    unit/test_height_normals.cpp
    unit/test_height_windows.cpp
    unit/test_image.cpp
    unit/test_image_compose.cpp
    unit/test_lesson_off.cpp
    unit/test_lighting.cpp
    unit/test_mesh_data.cpp
    unit/test_noise.cpp
    unit/test_nrrd.cpp
    unit/test_optics.cpp
    unit/test_params.cpp
    unit/test_params_json.cpp
    unit/test_plot.cpp
    unit/test_procedural.cpp
    unit/test_shader_fuzz.cpp
    unit/test_shader_source.cpp
    unit/test_slices.cpp
    unit/test_split_view.cpp
    unit/test_sun_shadows.cpp
    unit/test_underwater_light.cpp
    unit/test_volume_sampler.cpp
    unit/test_water_math.cpp
    unit/test_wave_plot.cpp
    unit/test_wave_settings.cpp
    unit/test_waves.cpp
    nrrd_reader.cpp)
target_link_libraries(unit_tests PRIVATE lesson08_math Catch2::Catch2 water_warnings)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(unit_tests TEST_PREFIX "unit: "
    PROPERTIES LABELS unit TIMEOUT ${WATER_TEST_TIMEOUT})

# Tests on the real driver: each GLSL helper against its C++ twin, the noise texture,
# framebuffers, the pass timer, shader errors and hot reload.
add_executable(gl_tests
    main.cpp
    gl/gl_context.cpp
    gl/test_caustics_energy.cpp
    gl/test_floating_heights.cpp
    gl/test_frame_limits.cpp
    gl/test_gl_objects.cpp
    gl/test_gpu_timer.cpp
    gl/test_noise_texture.cpp
    gl/test_parity_caustics.cpp
    gl/test_parity_color_space.cpp
    gl/test_parity_fog.cpp
    gl/test_parity_height_normals.cpp
    gl/test_parity_lighting.cpp
    gl/test_parity_optics.cpp
    gl/test_parity_underwater_light.cpp
    gl/test_parity_water.cpp
    gl/test_parity_waves.cpp
    gl/test_shader_errors.cpp
    gl/test_uniform_check.cpp)
target_include_directories(gl_tests PRIVATE gl)
target_link_libraries(gl_tests PRIVATE lesson08 Catch2::Catch2 water_warnings)
target_compile_definitions(gl_tests PRIVATE WATER_SHADER_DIR="${WATER_SHADER_DIR}")
catch_discover_tests(gl_tests TEST_PREFIX "gl: "
    PROPERTIES LABELS gl TIMEOUT ${WATER_TEST_TIMEOUT})

# The run loop with a real window (its own executable: each run opens and closes GLFW).
add_executable(run_loop_tests main.cpp gl/test_run_loop.cpp gl/test_frame_target.cpp)
target_link_libraries(run_loop_tests PRIVATE water_app glfw Catch2::Catch2 water_warnings)
target_compile_definitions(run_loop_tests PRIVATE WATER_SHADER_DIR="${WATER_SHADER_DIR}")
# With Xlib, the test minimises the window as a window manager would (Xvfb has none).
find_package(X11)
if(X11_FOUND)
    target_link_libraries(run_loop_tests PRIVATE X11::X11)
    target_compile_definitions(run_loop_tests PRIVATE WATER_TEST_X11)
endif()
catch_discover_tests(run_loop_tests TEST_PREFIX "gl: "
    PROPERTIES LABELS gl TIMEOUT ${WATER_TEST_TIMEOUT})

# Every parameter at the ends of its range, rendered into a float target: no NaN, no infinity
# (its own executable: each run opens and closes GLFW).
add_executable(range_end_tests main.cpp gl/test_range_ends.cpp)
target_link_libraries(range_end_tests PRIVATE lesson08 glfw Catch2::Catch2 water_warnings)
catch_discover_tests(range_end_tests TEST_PREFIX "gl: "
    PROPERTIES LABELS gl TIMEOUT ${WATER_TEST_TIMEOUT})

# Compares a rendered PNG with its reference (used by the golden-image tests).
add_executable(image_compare tools/image_compare.cpp)
target_link_libraries(image_compare PRIVATE water_core water_warnings)

# One check of a rendered image (size, a region's colour, two regions alike or not), for the
# command-line tests that must show their effect in the picture.
add_executable(image_probe tools/image_probe.cpp)
target_link_libraries(image_probe PRIVATE water_core water_warnings)
# Runs a chapter as a real process with generated argument lists (the command-line fuzz test).
add_executable(cli_fuzz tools/cli_fuzz.cpp)
target_include_directories(cli_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cli_fuzz PRIVATE water_warnings)
# Reads a plotted curve back from a screenshot (chapter 04's superposition plot).
add_executable(plot_probe tools/plot_probe.cpp)
target_link_libraries(plot_probe PRIVATE water_core water_warnings)
# Reads chapter 05's normal view back and compares it with the C++ twins.
add_executable(normal_probe tools/normal_probe.cpp)
target_link_libraries(normal_probe PRIVATE lesson08_math water_warnings)
# Reads chapter 07's floating ball's waterline back and compares it with the CPU's water.
add_executable(waterline_probe tools/waterline_probe.cpp)
target_link_libraries(waterline_probe PRIVATE lesson08_math water_warnings)
# Reads chapter 06's Fresnel weight back at known view angles.
add_executable(fresnel_probe tools/fresnel_probe.cpp)
target_link_libraries(fresnel_probe PRIVATE lesson08_math water_warnings)

# Golden images: each chapter and view rendered small at a fixed time, compared with
# tests/golden/<chapter>_<view>.png. scripts/update-golden.sh regenerates them on purpose.
#   water_golden_test(<chapter> <view>)
# A chapter that calls a technique frozen into common/ after an earlier chapter taught it is
# also checked against that chapter's reference with its own lesson switched off, so the frozen
# copy cannot drift from the lesson:
#   water_golden_test(<chapter> <view> AS <earlier chapter> SET <name=value>...)
set(WATER_GOLDEN_ARGS --headless --size 320x180 --time 2 CACHE INTERNAL "")
set(golden ${CMAKE_CURRENT_SOURCE_DIR}/golden)
#   water_golden_test(<chapter> <view> VARIANT <name> SET <name=value>...)   (another reference)
function(water_golden_test chapter view)
    cmake_parse_arguments(G "" "AS;AT;VARIANT" "SET" ${ARGN})
    set(args ${WATER_GOLDEN_ARGS} --view ${view})
    set(suffix "")
    if(G_AT)
        list(APPEND args --time ${G_AT})  # the last --time wins
        set(suffix "_t${G_AT}")
    endif()
    if(G_VARIANT)
        set(suffix "${suffix}_${G_VARIANT}")
    endif()
    foreach(setting IN LISTS G_SET)
        list(APPEND args --set ${setting})
    endforeach()
    if(G_AS)
        set(reference ${G_AS}_${view})
        set(name "${chapter}_${view} with its lesson off renders ${reference}")
        set(output ${chapter}_${view}_as_${G_AS})
    else()
        set(reference ${chapter}_${view}${suffix})
        set(name ${reference})
        set(output ${reference})
    endif()
    add_test(NAME "golden: ${name}"
        COMMAND ${CMAKE_COMMAND}
            -DCHAPTER=$<TARGET_FILE:ch${chapter}>
            -DCOMPARE=$<TARGET_FILE:image_compare>
            "-DARGS=${args}"
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/golden/${output}.png
            -DREFERENCE=${CMAKE_CURRENT_SOURCE_DIR}/golden/${reference}.png
            -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.cmake)
    # The references are Mesa llvmpipe's pictures: render with it on any machine (with a GPU,
    # GLVND picks Mesa and Mesa its software rasteriser), so a student's GPU does not fail them.
    set_tests_properties("golden: ${name}" PROPERTIES LABELS "gl;golden"
        ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;__GLX_VENDOR_LIBRARY_NAME=mesa")
endfunction()

water_golden_test(01_ads_lighting front)
water_golden_test(01_ads_lighting side)
water_golden_test(01_ads_lighting top)
water_golden_test(02_reflection_refraction above)
water_golden_test(02_reflection_refraction below)
water_golden_test(03_noise above)
water_golden_test(03_noise below)
# Chapter 03 draws chapter 02's passes with chapters/02_reflection_refraction/pool_water.cpp.
foreach(view above below)
    water_golden_test(03_noise ${view} AS 02_reflection_refraction
        SET noise.panels=off noise.onWater=0 passes.insets=on)
endforeach()

# The golden tests can fail. Chapter 01 with its light marker drawing nothing (9 to 36 pixels
# at 320x180) must fail against each reference, which the same render with the marker passes;
# and a plain ctest run with WATER_UPDATE_GOLDEN in its environment must still compare: a
# wrong reference fails and stays as it was (only scripts/update-golden.sh updates them).
set(WATER_MESA_ENV "LIBGL_ALWAYS_SOFTWARE=1;__GLX_VENDOR_LIBRARY_NAME=mesa")
foreach(view front side top)
    add_test(NAME "golden: 01_ads_lighting_${view} without the light marker fails"
        COMMAND ${CMAKE_COMMAND}
            -DCHAPTER=$<TARGET_FILE:ch01_ads_lighting>
            -DCOMPARE=$<TARGET_FILE:image_compare>
            "-DARGS=${WATER_GOLDEN_ARGS};--view;${view}"
            -DREFERENCE=${golden}/01_ads_lighting_${view}.png
            -DSHADERS=${WATER_SHADER_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/golden_must_fail/no_marker_${view}
            -DGOLDEN_TEST=${CMAKE_CURRENT_SOURCE_DIR}/golden_test.cmake
            -DDISCARD=01_ads_lighting/marker.frag
            -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_must_fail_test.cmake)
    set_tests_properties("golden: 01_ads_lighting_${view} without the light marker fails"
        PROPERTIES LABELS "gl;golden" ENVIRONMENT "${WATER_MESA_ENV}")
endforeach()
add_test(NAME "golden: WATER_UPDATE_GOLDEN in the environment still compares"
    COMMAND ${CMAKE_COMMAND}
        -DCHAPTER=$<TARGET_FILE:ch01_ads_lighting>
        -DCOMPARE=$<TARGET_FILE:image_compare>
        "-DARGS=${WATER_GOLDEN_ARGS};--view;front"
        -DREFERENCE=${golden}/01_ads_lighting_front.png
        -DWRONG_REFERENCE=${golden}/01_ads_lighting_side.png
        -DSHADERS=${WATER_SHADER_DIR}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/golden_must_fail/update_from_environment
        -DGOLDEN_TEST=${CMAKE_CURRENT_SOURCE_DIR}/golden_test.cmake
        -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_must_fail_test.cmake)
set_tests_properties("golden: WATER_UPDATE_GOLDEN in the environment still compares"
    PROPERTIES LABELS "gl;golden" ENVIRONMENT "${WATER_MESA_ENV};WATER_UPDATE_GOLDEN=1")
# A render checked against another one's reference (its file named otherwise) is only ever
# compared, also when update-golden.sh runs it.
add_test(NAME "golden: update-golden.sh only compares a render named otherwise than its reference"
    COMMAND ${CMAKE_COMMAND}
        -DCHAPTER=$<TARGET_FILE:ch01_ads_lighting>
        -DCOMPARE=$<TARGET_FILE:image_compare>
        "-DARGS=${WATER_GOLDEN_ARGS};--view;front"
        -DREFERENCE=${golden}/01_ads_lighting_front.png
        -DWRONG_REFERENCE=${golden}/01_ads_lighting_side.png
        -DUPDATE=ON
        -DSHADERS=${WATER_SHADER_DIR}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/golden_must_fail/update_other_name
        -DGOLDEN_TEST=${CMAKE_CURRENT_SOURCE_DIR}/golden_test.cmake
        -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_must_fail_test.cmake)
set_tests_properties(
    "golden: update-golden.sh only compares a render named otherwise than its reference"
    PROPERTIES LABELS "gl;golden" ENVIRONMENT "${WATER_MESA_ENV}")

# Chapter 08 draws chapter 07's animation, light and floating with
# chapters/07_animated_water/animated_water.cpp and shaders/common/light/: without caustics it is chapter 07.
# Its own pictures: both models (the photons are the default), the comparison, and the dive at
# the crossing.
foreach(view above below)
    water_golden_test(08_caustics ${view})
    water_golden_test(08_caustics ${view} VARIANT bands SET caustics.model=bands)
    water_golden_test(08_caustics ${view} AS 07_animated_water
        SET caustics.model=bands caustics.intensity=0 shadows.sun=off
        passes.reflectionScale=0.5 passes.refractionScale=0.5)
endforeach()
water_golden_test(08_caustics below VARIANT compare SET caustics.compare=on)
water_golden_test(08_caustics dive AT 3)
# And every other view of the complete scene.
foreach(view surface top up)
    water_golden_test(08_caustics ${view})
endforeach()

# Chapter 07 draws chapter 06's water with chapters/06_fresnel_fog/optical_water.cpp and
# shaders/06_fresnel_fog/: with the sun unbent (as in chapter 06), no floating objects and the waves' own
# speed, it is chapter 06. Its own pictures at two times: the waves and the objects move.
foreach(view above below surface top up)
    water_golden_test(07_animated_water ${view})
endforeach()
foreach(view above below)
    water_golden_test(07_animated_water ${view} AT 3.5)
    water_golden_test(07_animated_water ${view} AS 06_fresnel_fog
        SET sunlight.refracted=off float.objects=off fresnel.plot=on waves.preset=paper)
endforeach()

# Chapter 06 draws chapter 05's normals with chapters/05_wave_normals/lit_waves.cpp: with chapter 02's
# fixed mix, no distortion and no fog, it is chapter 05.
foreach(view above below up top)
    water_golden_test(06_fresnel_fog ${view})
endforeach()
# Paths that a parity test covers but no picture did: the exp fog in the air and the fog model
# under water, and the central-difference normals read from the height map.
water_golden_test(06_fresnel_fog below VARIANT fogs SET fog.model=exp underwater.model=fog)
water_golden_test(06_fresnel_fog above VARIANT fogs SET fog.model=exp underwater.model=fog)
water_golden_test(06_fresnel_fog above VARIANT central SET normals.method=central)
foreach(view above below)
    water_golden_test(06_fresnel_fog ${view} AS 05_wave_normals
        SET fresnel.model=constant distortion.strength=0 fog.model=off underwater.model=off
            fresnel.plot=off normals.strength=4)
endforeach()

# Chapter 05 draws chapter 04's waves with chapters/04_sine_waves/sine_wave_water.cpp: without its lighting,
# and with chapter 04's panels, it is chapter 04.
foreach(view above below)
    water_golden_test(05_wave_normals ${view})
    water_golden_test(05_wave_normals ${view} AS 04_sine_waves
        SET lighting.specular=0 lighting.diffuse=0 waves.plot=on waves.slicePanel=on)
endforeach()
water_golden_test(05_wave_normals up)
water_golden_test(05_wave_normals top)

# Chapter 04 draws chapter 03's noise with chapters/03_noise/noisy_water.cpp: with the waves out of
# the volume, the time fixed at the slice, the flat water and no plot, it is chapter 03.
foreach(view above below)
    water_golden_test(04_sine_waves ${view})
    water_golden_test(04_sine_waves ${view} AS 03_noise
        SET waves.weight=0 waves.animate=off waves.displace=off waves.plot=off
            waves.slicePanel=off noise.panels=on noise.onWater=0.8)
endforeach()

# Same arguments, same bytes: every chapter, rendered twice with an animated (unfixed) clock.
function(water_same_image_test chapter)
    add_test(NAME "same image: ${chapter}"
        COMMAND ${CMAKE_COMMAND}
            -DCHAPTER=$<TARGET_FILE:ch${chapter}>
            "-DARGS=--headless;--size;320x180;--frames;3;--ui"
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/same/${chapter}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/same_image_test.cmake)
    set_tests_properties("same image: ${chapter}" PROPERTIES LABELS "gl;golden")
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/same)
water_same_image_test(01_ads_lighting)
water_same_image_test(02_reflection_refraction)
water_same_image_test(03_noise)
water_same_image_test(04_sine_waves)
water_same_image_test(05_wave_normals)
water_same_image_test(06_fresnel_fog)
water_same_image_test(07_animated_water)
water_same_image_test(08_caustics)

# Compare mode (--set compare=on) of every chapter, in every view: the left half is the chapter
# with its declared lesson-off settings, the right half as it is, pixel for pixel; a chapter with
# none says why and refuses compare=on (tests/compare_mode_test.cmake).
get_property(water_chapters GLOBAL PROPERTY WATER_CHAPTERS)
foreach(chapter IN LISTS water_chapters)
    add_test(NAME "compare mode: ${chapter}"
        COMMAND ${CMAKE_COMMAND}
            -DCHAPTER=$<TARGET_FILE:ch${chapter}>
            -DTOOL=$<TARGET_FILE:image_compose>
            "-DARGS=--headless;--size;320x180;--time;2"
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/compare_mode/${chapter}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_mode_test.cmake)
    set_tests_properties("compare mode: ${chapter}" PROPERTIES LABELS "gl;cli"
        TIMEOUT ${WATER_LONG_TEST_TIMEOUT})
endforeach()

# Command-line and bad-input tests: run a chapter, check its exit status and its message.
# water_cli_test(NAME <name> EXIT <status> [OUTPUT <regex>] [GL] [WINDOW] [ENV <VAR=value>...]
#                [NO_FILE <path>]
#                [CHAPTER <folder> | SCRIPT <scripts/ file>] ARGS <arguments...>
#                [OTHER_ARGS <arguments...>] [CHECK <image check>...])
# A SCRIPT runs with the built executables (SKIP_BUILD=1, WATER_BUILD_DIR=this build).
# A chapter runs --headless (one frame, unless --frames N or --benchmark N says otherwise), so
# that a regression that lets a bad argument through fails in seconds instead of opening a
# window that never closes; WINDOW marks a test that runs in a window on purpose, with --frames N.
# With CHECK, the run writes a screenshot ("shot") and each check is one image_probe command line
# on it (tests/tools/image_probe.cpp); OTHER_ARGS renders a second screenshot ("other") to
# compare with, e.g. the same frame with one parameter changed.
function(water_cli_test)
    cmake_parse_arguments(T "GL;WINDOW" "NAME;EXIT;OUTPUT;NO_FILE;CHAPTER;SCRIPT"
        "ARGS;ENV;OTHER_ARGS;CHECK" ${ARGN})
    if(NOT T_CHAPTER)
        set(T_CHAPTER 01_ads_lighting)
    endif()
    if(NOT T_SCRIPT)
        foreach(run ARGS OTHER_ARGS)
            if(NOT DEFINED T_${run})
                continue()
            endif()
            set(needs --headless)
            if(T_WINDOW AND run STREQUAL "ARGS")
                set(needs --frames)
            endif()
            if(NOT needs IN_LIST T_${run})
                message(FATAL_ERROR "cli test '${T_NAME}': its ${run} must have ${needs}")
            endif()
        endforeach()
    endif()
    set(image_args "")
    if(T_CHECK)
        string(MAKE_C_IDENTIFIER "${T_NAME}" id)
        set(image_args -DSHOT=${CMAKE_CURRENT_BINARY_DIR}/cli/${id}.png
            -DOTHER=${CMAKE_CURRENT_BINARY_DIR}/cli/${id}_other.png
            -DPROBE=$<TARGET_FILE:image_probe>)
    endif()
    set(command $<TARGET_FILE:ch${T_CHAPTER}>)
    if(T_SCRIPT)
        set(command ${PROJECT_SOURCE_DIR}/scripts/${T_SCRIPT})
        list(APPEND T_ENV SKIP_BUILD=1 WATER_BUILD_DIR=${CMAKE_BINARY_DIR})
    endif()
    add_test(NAME "cli: ${T_NAME}"
        COMMAND ${CMAKE_COMMAND}
            -DCOMMAND=${command}
            "-DARGS=${T_ARGS}"
            -DEXPECT_EXIT=${T_EXIT}
            "-DEXPECT_OUTPUT=${T_OUTPUT}"
            "-DNO_FILE=${T_NO_FILE}"
            ${image_args} "-DCHECKS=${T_CHECK}" "-DOTHER_ARGS=${T_OTHER_ARGS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
    set(labels cli)
    if(T_GL)
        list(APPEND labels gl)
    endif()
    set_tests_properties("cli: ${T_NAME}" PROPERTIES LABELS "${labels}" ENVIRONMENT "${T_ENV}")
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cli)

water_cli_test(NAME "unknown flag" EXIT 2 OUTPUT "unknown argument '--bogus'" ARGS --headless --bogus)
water_cli_test(NAME "size 0x0" EXIT 2 OUTPUT "bad argument '--size 0x0'.*WxH" ARGS --headless --size 0x0)
water_cli_test(NAME "size malformed" EXIT 2 OUTPUT "'--size big'" ARGS --headless --size big)
water_cli_test(NAME "time negative" EXIT 2 OUTPUT "'--time -3'" ARGS --headless --time -3)
water_cli_test(NAME "frames zero" EXIT 2 OUTPUT "'--frames 0'" ARGS --headless --frames 0)
water_cli_test(NAME "missing value" EXIT 2 OUTPUT "missing value for '--screenshot'" ARGS --headless --screenshot)
water_cli_test(NAME "unknown parameter" EXIT 2 OUTPUT "--set nosuch.param=1.*unknown parameter"
    ARGS --headless --set nosuch.param=1)
water_cli_test(NAME "parameter out of range" EXIT 2 OUTPUT "light.intensity.*0..3"
    ARGS --headless --set light.intensity=9)
water_cli_test(NAME "bad choice" EXIT 2 OUTPUT "phong\\|blinn-phong" ARGS --headless --set shading.model=flat)
water_cli_test(NAME "unknown view" EXIT 2 OUTPUT "'--view nowhere'.*front, side, top"
    ARGS --headless --view nowhere)
water_cli_test(NAME "missing shader folder" EXIT 1
    OUTPUT "shader folder not found: /nonexistent/shaders/01_ads_lighting"
    ARGS --headless --shaders /nonexistent/shaders)
water_cli_test(NAME "unwritable screenshot" EXIT 1 OUTPUT "cannot write screenshot /nonexistent-dir/a.png"
    NO_FILE /nonexistent-dir/a.png ARGS --headless --screenshot /nonexistent-dir/a.png)
water_cli_test(NAME "help" EXIT 0 OUTPUT "--headless.*--benchmark N.*views: front side top" ARGS --headless --help)
water_cli_test(NAME "list params" EXIT 0
    OUTPUT "name +value +range +glsl +meaning.*light.intensity +1 +0..3 +uniform +I_light.*\
light.height +2.6 +0.3..6 +CPU +height"
    ARGS --headless --list-params)
# Chapter 01 is the first: its compare switch says why it compares nothing (there is no
# chapter 00 to look like).
water_cli_test(NAME "01 compare help names no chapter before it" EXIT 0
    OUTPUT "\ncompare .*split the frame, lesson off and on .no comparison in this chapter: chapter 01 is the first"
    ARGS --headless --list-params)
water_cli_test(NAME "list params after set" EXIT 0 OUTPUT "shading.model +blinn-phong"
    ARGS --headless --set shading.model=blinn-phong --list-params)
# The command line under fuzzing: 200 generated argument lists (seeded) run against chapter 01
# as real processes, each headless, at most 64x64 and a few frames (most end at the command
# line, without a GL context); each must exit 0, 1 or 2, with one line on stderr on error, and
# never crash. The bulk (thousands of lists) is parsed in-process by the unit test
# "fuzz: every generated command line ...".
add_test(NAME "cli: fuzzed command lines exit 0, 1 or 2 with one line, never crash"
    COMMAND cli_fuzz $<TARGET_FILE:ch01_ads_lighting> ${WATER_SHADER_DIR}
        ${CMAKE_CURRENT_BINARY_DIR}/cli_fuzz 200 20240601)
# (Under AddressSanitizer, as in the asan preset: the leaks it reports are the GL driver's.)
set_tests_properties("cli: fuzzed command lines exit 0, 1 or 2 with one line, never crash"
    PROPERTIES LABELS "cli;gl" ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
# One grammar for numbers and colours (README "Running a chapter"): decimal, no spaces, finite
# values in range; #rrggbb or R,G,B in 0..1; no value empty.
water_cli_test(NAME "size with spaces" EXIT 2 OUTPUT "bad argument '--size  160x 90': expected --size WxH"
    ARGS --headless --size " 160x 90")
water_cli_test(NAME "frames in hexadecimal" EXIT 2 OUTPUT "bad argument '--frames 0x2': expected --frames N"
    ARGS --headless --frames 0x2)
water_cli_test(NAME "time in hexadecimal" EXIT 2 OUTPUT "bad argument '--time 0x10'"
    ARGS --headless --time 0x10)
water_cli_test(NAME "empty view" EXIT 2 OUTPUT "bad argument '--view \"\"': expected --view NAME"
    ARGS --headless --view=)
water_cli_test(NAME "colour with a sign" EXIT 2 OUTPUT "bad value '#-00001' for light.color: expected a colour #rrggbb"
    ARGS --headless "--set=light.color=#-00001")
water_cli_test(NAME "colour in hexadecimal with 0x" EXIT 2 OUTPUT "bad value '#0x00ff' for light.color"
    ARGS --headless "--set=light.color=#0x00ff")
water_cli_test(NAME "colour with a fourth comma" EXIT 2 OUTPUT "bad value '1,1,1,' for light.color"
    ARGS --headless --set light.color=1,1,1,)
water_cli_test(NAME "integer parameter in hexadecimal" CHAPTER 03_noise EXIT 2
    OUTPUT "bad value '0x10' for noise.seed: expected a whole number" ARGS --headless --set noise.seed=0x10)
water_cli_test(NAME "power of two in hexadecimal" CHAPTER 03_noise EXIT 2
    OUTPUT "bad value '0x20' for noise.size: expected a whole number" ARGS --headless --set noise.size=0x20)
water_cli_test(NAME "a denormal in range is a number" CHAPTER 04_sine_waves EXIT 0
    OUTPUT "\nwave1.direction +0 " ARGS --headless --set wave1.direction=1e-310 --list-params)
# The size is capped before any window opens: 8192 on a side and 8192x4096 pixels (16384x16384
# took 36 s and 5.5 GB).
water_cli_test(NAME "size over 8192 a side" CHAPTER 04_sine_waves EXIT 2
    OUTPUT "bad argument '--size 16384x16384': expected --size WxH, W and H whole numbers in 1..8192"
    ARGS --headless --size 16384x16384)
water_cli_test(NAME "size over 8192x4096 pixels" CHAPTER 04_sine_waves EXIT 2
    OUTPUT "'--size 8192x8192'.*at most 33554432 \\(8192x4096\\)" ARGS --headless --size 8192x8192)
# A benchmark is honest about its first frame, and counts its own frames.
water_cli_test(NAME "benchmark of one frame" EXIT 2 OUTPUT "'--benchmark 1': expected --benchmark N, N a whole number in 2..100000"
    ARGS --headless --benchmark 1)
water_cli_test(NAME "benchmark with --frames" EXIT 2 OUTPUT "'--frames 1': --benchmark N renders N frames.*not both"
    ARGS --headless --benchmark 3 --frames 1)
water_cli_test(NAME "benchmark leaves the warm-up frame out" CHAPTER 03_noise GL EXIT 0
    OUTPUT "benchmark: 03_noise, 2 frames at 64x36.*\nwarm-up: one frame before these, not counted"
    ARGS --headless --size 64x36 --benchmark 2 --set compare=on)
water_cli_test(NAME "needs OpenGL 3.3 core" GL EXIT 1
    OUTPUT "OpenGL 3.3 core profile is required, but this system offers OpenGL 3.0"
    ENV MESA_GL_VERSION_OVERRIDE=3.0 LIBGL_ALWAYS_SOFTWARE=1 __GLX_VENDOR_LIBRARY_NAME=mesa
    ARGS --headless)
water_cli_test(NAME "headless frame" GL EXIT 0 OUTPUT "wrote .*cli_frame.png \\(64x48\\)"
    ARGS --headless --size 64x48 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/cli_frame.png)
water_cli_test(NAME "benchmark" GL EXIT 0 OUTPUT "GPU timer query.*scene +[0-9.]+ +[0-9.]+.*whole frame.*frames per second"
    ARGS --headless --size 320x180 --benchmark 5)
# The image checks below compare with the golden references (rendered at 320x180, --time 2):
# a render of the same view at another size has about the same mean colour over the same part
# of the view, and its centre pixel shows what the reference shows at its centre.
# 1x1: the one pixel is the centre of the side view, the cube's dark face (20,1,1 in the
# reference's 8x6 pixels below the centre). 4096x2304 (10x the pixels of 1280x720; llvmpipe
# allows up to 16384): the whole picture has the reference's mean colour.
water_cli_test(NAME "tiny and huge sizes" GL EXIT 0
    ARGS --headless --size 1x1 --frames 2 --time 2 --view side
    OTHER_ARGS --headless --size 4096x2304 --time 2
    CHECK "shot size 1 1" "shot samecolor all ${golden}/01_ads_lighting_side.png 156,89,8,6 3"
          "other size 4096 2304" "other samecolor all ${golden}/01_ads_lighting_front.png all 2")
# The panel covers the left of the picture (about 370 of 640 pixels); the rest is unchanged.
water_cli_test(NAME "ui headless" GL EXIT 0 ARGS --headless --size 640x360 --ui --frames 2
    OTHER_ARGS --headless --size 640x360 --frames 2
    CHECK "shot differs 0,0,360,360 other 0,0,360,360 20"
          "shot same 380,0,260,360 other 380,0,260,360 0")

# Chapter 02: the water views, and framebuffers at extreme sizes.
water_cli_test(NAME "02 unknown view" CHAPTER 02_reflection_refraction EXIT 2
    OUTPUT "'--view sideways'.*above, below" ARGS --headless --view sideways)
# The centre of the above view is water: the one pixel must have its colour (reflection and
# refraction textures of 1x1 and 0x0, which the framebuffers keep as 1x1).
water_cli_test(NAME "02 size 1x1" CHAPTER 02_reflection_refraction GL EXIT 0
    ARGS --headless --size 1x1 --frames 2 --time 2
    CHECK "shot size 1 1"
          "shot samecolor all ${golden}/02_reflection_refraction_above.png 156,86,8,8 3")
# The centre eighth of the picture against the same angle of view in the reference (64 rows
# and 180 rows span the same vertical field of view: 8 pixels here are 22.5 there).
water_cli_test(NAME "02 size 64x64 below" CHAPTER 02_reflection_refraction GL EXIT 0
    ARGS --headless --size 64x64 --view below --frames 2 --time 2
    CHECK "shot size 64 64"
          "shot samecolor 28,28,8,8 ${golden}/02_reflection_refraction_below.png 150,80,20,20 4")
# A reflection texture of 480x270 under a 1920x1080 frame: the part above the insets looks
# like the reference (the insets themselves show the coarser reflection).
water_cli_test(NAME "02 size 1920x1080" CHAPTER 02_reflection_refraction GL EXIT 0
    ARGS --headless --size 1920x1080 --time 2 --set passes.reflectionScale=0.25
    CHECK "shot size 1920 1080"
          "shot samecolor 0,0,1920,700 ${golden}/02_reflection_refraction_above.png 0,0,320,116 2")
# In a window the panel is drawn: the frame read back from the window is the headless frame
# with --ui (a level apart at a few pixels of the window's own framebuffer: a mean of 0.01).
water_cli_test(NAME "02 in a window" CHAPTER 02_reflection_refraction GL EXIT 0
    WINDOW ARGS --size 320x200 --frames 3 --view below --time 2
    OTHER_ARGS --headless --ui --size 320x200 --frames 3 --view below --time 2
    CHECK "shot size 320 200" "shot same all other all 0.01")
# The insets are 80x45 at 8 pixels from the bottom-left corner (frame / 4): without them that
# corner shows the scene; above them, nothing changes.
water_cli_test(NAME "02 insets off" CHAPTER 02_reflection_refraction GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --set passes.insets=off --set water.height=-0.5
    OTHER_ARGS --headless --size 320x180 --time 2 --set water.height=-0.5
    CHECK "shot differs 8,127,80,45 other 8,127,80,45 30"
          "shot differs 96,127,80,45 other 96,127,80,45 30"
          "shot same 0,0,320,120 other 0,0,320,120 0")

# Compare mode in a window is the headless split with the panel (but for the window's measured
# frame rate, which the headless panel does not show), and its divider (light grey, 235) shows
# above the panel.
water_cli_test(NAME "03 compare in a window" CHAPTER 03_noise GL EXIT 0
    WINDOW ARGS --size 320x200 --frames 3 --time 2 --set compare=on --view below
    OTHER_ARGS --headless --ui --size 320x200 --frames 3 --time 2 --set compare=on --view below
    CHECK "shot same all other all 0.05" "shot color 159,0,2,8 235,235,235 0")
# At 1x1 the divider covers the one pixel; at 3x1 it covers two, and the third is the chapter
# as it is.
water_cli_test(NAME "03 compare at 1x1" CHAPTER 03_noise GL EXIT 0
    ARGS --headless --size 1x1 --frames 2 --set compare=on --set noise.size=16 --set noise.zoom=4
    CHECK "shot color all 235,235,235 0")
water_cli_test(NAME "03 compare at 3x1" CHAPTER 03_noise GL EXIT 0
    ARGS --headless --size 3x1 --frames 2 --set compare=on --set noise.size=16 --set noise.zoom=4
    OTHER_ARGS --headless --size 3x1 --frames 2 --set noise.size=16 --set noise.zoom=4
    CHECK "shot color 0,0,2,1 235,235,235 0" "shot same 2,0,1,1 other 2,0,1,1 0")
water_cli_test(NAME "03 compare benchmark times both renders" CHAPTER 03_noise GL EXIT 0
    OUTPUT "off:reflection +[0-9.]+.*\nreflection +[0-9.]+.*\nsplit +[0-9.]+"
    ARGS --headless --size 160x90 --benchmark 3 --set compare=on)
water_cli_test(NAME "01 has no comparison" EXIT 2
    OUTPUT "'--set compare=on': no comparison in this chapter: chapter 01 is the first chapter"
    ARGS --headless --set compare=on)
water_cli_test(NAME "01 help says why there is no comparison" EXIT 0
    OUTPUT "compare: no comparison in this chapter: chapter 01 is the first chapter" ARGS --headless --help)

# scripts/compare.sh: two chapters side by side (tests/compare_script_test.cmake), and its bad
# input: each refused with its status and message, and no file left.
add_test(NAME "compare.sh: halves are the chapters' own renders; a chapter has no difference with itself"
    COMMAND ${CMAKE_COMMAND}
        -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/compare.sh -DBUILD=${CMAKE_BINARY_DIR}
        -DTOOL=$<TARGET_FILE:image_compose>
        -DCH_A=$<TARGET_FILE:ch02_reflection_refraction> -DCH_B=$<TARGET_FILE:ch03_noise>
        -DA=02 -DB=03 -DVIEW=below -DWORK=${CMAKE_CURRENT_BINARY_DIR}/compare_script
        -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_script_test.cmake)
set_tests_properties("compare.sh: halves are the chapters' own renders; a chapter has no difference with itself"
    PROPERTIES LABELS "gl;cli" TIMEOUT ${WATER_TEST_TIMEOUT})
set(water_no_file ${CMAKE_CURRENT_BINARY_DIR}/compare_refused.png)
water_cli_test(NAME "compare.sh no such chapter" SCRIPT compare.sh EXIT 2
    OUTPUT "no chapter '99'; there are: 01 02" NO_FILE ${water_no_file}
    ARGS 02 99 -o ${water_no_file})
water_cli_test(NAME "compare.sh chapter number malformed" SCRIPT compare.sh EXIT 2
    OUTPUT "no chapter 'two'" NO_FILE ${water_no_file} ARGS two 03 -o ${water_no_file})
water_cli_test(NAME "compare.sh view one chapter lacks" SCRIPT compare.sh EXIT 2
    OUTPUT "chapter 01 has no view 'below'; its views: front side top" NO_FILE ${water_no_file}
    ARGS 01 02 --view below -o ${water_no_file})
water_cli_test(NAME "compare.sh threshold out of range" SCRIPT compare.sh EXIT 2
    OUTPUT "bad argument '--threshold 300': expected a number of levels, 0..254"
    ARGS 02 03 --difference --threshold 300)
water_cli_test(NAME "compare.sh parameter neither has" SCRIPT compare.sh EXIT 2
    OUTPUT "'--set nosuch.param=1': neither chapter 02 nor 03 has a parameter 'nosuch.param'"
    NO_FILE ${water_no_file} ARGS 02 03 --set nosuch.param=1 -o ${water_no_file})
water_cli_test(NAME "compare.sh bad value refused by the chapter" SCRIPT compare.sh EXIT 2
    OUTPUT "water.height: expected a number in -1.5..0.35" NO_FILE ${water_no_file}
    ARGS 02 03 --set water.height=9 -o ${water_no_file})
water_cli_test(NAME "compare.sh unwritable output" SCRIPT compare.sh EXIT 1
    OUTPUT "cannot write /nonexistent-dir/c.png: folder /nonexistent-dir does not exist"
    NO_FILE /nonexistent-dir/c.png ARGS 02 03 -o /nonexistent-dir/c.png)
water_cli_test(NAME "compare.sh a parameter of one chapter goes to it alone" SCRIPT compare.sh GL
    EXIT 0 OUTPUT "--set light.intensity=2: chapter 01 only.*wrote .*compare_routed.png \\(320x114\\)"
    ARGS 01 02 --view 02=below --set light.intensity=2 --size 160x90
        -o ${CMAKE_CURRENT_BINARY_DIR}/compare_routed.png)

# scripts/chapter-diff.sh: the lesson as a diff, and the chapters' machine-read headers.
# The lesson's files come from the chapter's folders themselves; the main.cpp diff comes last.
water_cli_test(NAME "chapter-diff 02 03 shows the files chapter 03 adds" SCRIPT chapter-diff.sh
    EXIT 0
    OUTPUT "new in chapter 03:\n  chapters/03_noise/CMakeLists.txt .*  chapters/03_noise/noise.cpp .*  shaders/03_noise/water.frag .*\\+\\+\\+ chapters/03_noise/noise.cpp.*\\+\\+\\+ shaders/03_noise/water.frag.*--- chapters/02_reflection_refraction/main.cpp\n\\+\\+\\+ chapters/03_noise/main.cpp"
    ARGS 02 03)
water_cli_test(NAME "chapter-diff 02 04 shows the files of chapters 03 and 04" SCRIPT chapter-diff.sh
    EXIT 0
    OUTPUT "new in chapters 03-04:\n  chapters/03_noise/CMakeLists.txt .*  chapters/04_sine_waves/waves.cpp "
    ARGS 02 04)
water_cli_test(NAME "chapter-diff --stat" SCRIPT chapter-diff.sh EXIT 0
    OUTPUT "chapters/03_noise/main.cpp +\\+[0-9]+ -[0-9]+\n.*noise.cpp +\\+[0-9]+ -0 \\(new\\).*[0-9]+ files, \\+[0-9]+ -[0-9]+ lines"
    ARGS 02 03 --stat)
water_cli_test(NAME "chapter-diff a chapter before the other" SCRIPT chapter-diff.sh EXIT 2
    OUTPUT "chapter 02 does not come after chapter 03" ARGS 03 02)
water_cli_test(NAME "chapter-diff no such chapter" SCRIPT chapter-diff.sh EXIT 2
    OUTPUT "no chapter '42'" ARGS 02 42)
water_cli_test(NAME "chapter headers name files that exist" SCRIPT chapter-diff.sh EXIT 0
    OUTPUT "ok: chapters/03_noise/main.cpp names chapters/03_noise/noise.cpp" ARGS --check)
add_test(NAME "cli: chapter-diff --check names each faulty header"
    COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/chapter-diff.sh
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/chapter_headers
        -P ${CMAKE_CURRENT_SOURCE_DIR}/chapter_headers_test.cmake)
set_tests_properties("cli: chapter-diff --check names each faulty header" PROPERTIES LABELS cli)

find_program(WATER_PYTHON3 NAMES python3 REQUIRED)
# The chapter pages: each from the second chapter on opens with its comparison images, and
# each ends with three to five exercises that name only parameters and files there are.
add_test(NAME "docs: pages open with their comparison, exercises name what exists"
    COMMAND ${WATER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_pages.py ${PROJECT_SOURCE_DIR}
        ${CMAKE_BINARY_DIR}/bin)
set_tests_properties("docs: pages open with their comparison, exercises name what exists"
    PROPERTIES LABELS cli)

# The drawn figures of the pages (chapter 02's cameras, chapter 08's bands) are current.
add_test(NAME "docs: the drawn figures are what tools/docs_figures draws"
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:docs_figures>
        -DDOCS=${PROJECT_SOURCE_DIR}/docs/images -DWORK=${CMAKE_CURRENT_BINARY_DIR}/docs_figures
        -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_figures_test.cmake)
set_tests_properties("docs: the drawn figures are what tools/docs_figures draws"
    PROPERTIES LABELS cli)

# The course site: scripts/build-site.sh (mkdocs --strict, Debian's packages, which
# scripts/install-deps.sh installs) builds it without a warning, with every chapter's page, the
# formulas in arithmatex's markup and KaTeX copied into the site.
add_test(NAME "docs: the course site builds with mkdocs --strict"
    COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/build-site.sh
        -DCHAPTERS=${PROJECT_SOURCE_DIR}/chapters -DWORK=${CMAKE_CURRENT_BINARY_DIR}/site
        -DWEB_SITE=${PROJECT_SOURCE_DIR}/build-web/site
        -P ${CMAKE_CURRENT_SOURCE_DIR}/site_test.cmake)
set_tests_properties("docs: the course site builds with mkdocs --strict"
    PROPERTIES LABELS cli TIMEOUT ${WATER_LONG_TEST_TIMEOUT})

# The browser's panel (web/panel.js), made in headless Chromium from each chapter's real
# parameters (--params-json): a control for each with its range and meaning, and one control of
# each kind moved, reaching the chapter as --set would and the page's address.
foreach(chapter IN LISTS water_chapters)
    add_test(NAME "web: the panel of ${chapter}"
        COMMAND ${WATER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/web/panel_test.py
            $<TARGET_FILE:ch${chapter}> ${PROJECT_SOURCE_DIR})
    set_tests_properties("web: the panel of ${chapter}" PROPERTIES LABELS web TIMEOUT 120)
endforeach()

# The chapters in the browser (scripts/build-web.sh, which scripts/test.sh runs first): each
# golden view rendered by the page in headless Chromium against the desktop's golden image, and
# one parameter moved through each page's panel against the desktop's --set of it
# (scripts/web-check.py says what it compares and within what).
add_test(NAME "web: the chapters in the browser, against the desktop"
    COMMAND ${WATER_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/web-check.py
        --native $<TARGET_FILE_DIR:ch01_ads_lighting>)
set_tests_properties("web: the chapters in the browser, against the desktop"
    PROPERTIES LABELS web TIMEOUT 1200)

# The costs page (scripts/benchmark.sh makes it; these never measure): it has numbers for
# every chapter there is and embeds its plots; and the script that writes it reads what
# --benchmark prints and takes the medians and marks the misses as worked out by hand.
add_test(NAME "docs: the costs page names every chapter"
    COMMAND ${WATER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_performance_page.py
        ${PROJECT_SOURCE_DIR})
set_tests_properties("docs: the costs page names every chapter" PROPERTIES LABELS cli)
add_test(NAME "docs: the costs page's script reads --benchmark's output"
    COMMAND ${WATER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_benchmark_results.py
        ${PROJECT_SOURCE_DIR}/scripts $<TARGET_FILE:ch01_ads_lighting>)
set_tests_properties("docs: the costs page's script reads --benchmark's output"
    PROPERTIES LABELS "cli;gl")

# Chapter 03: the noise volume's export, checked by an independent implementation.
add_test(NAME "noise: exported volume matches an independent implementation"
    COMMAND ${CMAKE_COMMAND}
        -DCHAPTER=$<TARGET_FILE:ch03_noise>
        -DPYTHON=${WATER_PYTHON3}
        -DORACLE=${CMAKE_CURRENT_SOURCE_DIR}/tools/noise_oracle.py
        -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/noise_32.nrrd
        -P ${CMAKE_CURRENT_SOURCE_DIR}/noise_export_test.cmake)
set_tests_properties("noise: exported volume matches an independent implementation"
    PROPERTIES LABELS "gl;cli")
# The parameter table on each chapter's page (docs/NN_name.md) is its executable's
# --list-params: every chapter that exists, found by its folder, so a new one is checked too.
add_test(NAME "docs: parameter tables match --list-params"
    COMMAND ${WATER_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/param_tables.py ${PROJECT_SOURCE_DIR}
        ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --check)
set_tests_properties("docs: parameter tables match --list-params" PROPERTIES LABELS cli)
water_cli_test(NAME "03 export to an unwritable path" CHAPTER 03_noise GL EXIT 1
    OUTPUT "/nonexistent-dir/n.nrrd" NO_FILE /nonexistent-dir/n.nrrd
    ARGS --headless --set noise.size=16 --set noise.zoom=4 --export-noise /nonexistent-dir/n.nrrd)
water_cli_test(NAME "03 export without a file" CHAPTER 03_noise EXIT 2
    OUTPUT "missing value for '--export-noise'" ARGS --headless --export-noise)
water_cli_test(NAME "03 size not a power of two" CHAPTER 03_noise EXIT 2
    OUTPUT "noise.size.*power of two" ARGS --headless --set noise.size=48)
# The zoom is capped at the size: zoom 64 on a 16-texel volume is the picture of zoom 16 (and
# not of zoom 8, so the comparison can tell the zooms apart).
water_cli_test(NAME "03 zoom larger than the volume" CHAPTER 03_noise GL EXIT 0
    ARGS --headless --size 320x180 --set noise.zoom=64 --set noise.size=16
    OTHER_ARGS --headless --size 320x180 --set noise.size=16 --set noise.zoom=16
    CHECK "shot same all other all 0")
water_cli_test(NAME "03 zoom 8 is not zoom 16" CHAPTER 03_noise GL EXIT 0
    ARGS --headless --size 320x180 --set noise.size=16 --set noise.zoom=8
    OTHER_ARGS --headless --size 320x180 --set noise.size=16 --set noise.zoom=16
    CHECK "shot differs all other all 3")
water_cli_test(NAME "03 export flag only in chapter 03" EXIT 2
    OUTPUT "unknown argument '--export-noise'" ARGS --headless --export-noise n.nrrd)

# Renders a chapter and checks its picture with a probe tool of tests/tools.
# water_probe_test(NAME <name> CHAPTER <chapter> ARGS <arguments...> PROBE <tool> <its arguments...>)
function(water_probe_test)
    cmake_parse_arguments(T "" "NAME;CHAPTER" "ARGS;PROBE" ${ARGN})
    list(POP_FRONT T_PROBE tool)
    string(MAKE_C_IDENTIFIER "${T_NAME}" id)
    add_test(NAME "cli: ${T_NAME}"
        COMMAND ${CMAKE_COMMAND}
            -DCHAPTER=$<TARGET_FILE:ch${T_CHAPTER}>
            "-DARGS=${T_ARGS}"
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/cli/${id}.png
            -DPROBE=$<TARGET_FILE:${tool}>
            "-DPROBE_ARGS=${T_PROBE}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/render_probe.cmake)
    set_tests_properties("cli: ${T_NAME}" PROPERTIES LABELS "cli;gl")
endfunction()

# Chapter 04: the waves' parameters, and the plot read back from the picture.
water_cli_test(NAME "04 no waves" CHAPTER 04_sine_waves EXIT 2
    OUTPUT "waves.count.*a whole number in 1..8" ARGS --headless --set waves.count=0)
water_cli_test(NAME "04 exponent not a whole number" CHAPTER 04_sine_waves EXIT 2
    OUTPUT "wave1.exponent.*a whole number in 1..6" ARGS --headless --set wave1.exponent=1.5)
water_cli_test(NAME "04 exponent zero" CHAPTER 04_sine_waves EXIT 2
    OUTPUT "wave2.exponent.*a whole number in 1..6" ARGS --headless --set wave2.exponent=0)
water_cli_test(NAME "04 unknown preset" CHAPTER 04_sine_waves EXIT 2
    OUTPUT "waves.preset.*paper\\|calm\\|choppy\\|pool" ARGS --headless --set waves.preset=stormy)
# A preset writes its waves when it is set: a --set after it still wins.
water_cli_test(NAME "04 preset, then one wave changed" CHAPTER 04_sine_waves EXIT 0
    OUTPUT "waves.count +2 .*wave1.amplitude +0.2 "
    ARGS --headless --set waves.preset=calm --set wave1.amplitude=0.2 --list-params)
# The displaced grid and the flat plane are different pictures; the waves move with the clock.
water_cli_test(NAME "04 displaced grid" CHAPTER 04_sine_waves GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --set waves.plot=off --set waves.wireframe=on
    OTHER_ARGS --headless --size 320x180 --time 2 --set waves.plot=off --set waves.displace=off
    CHECK "shot differs 60,40,200,70 other 60,40,200,70 2")
water_cli_test(NAME "04 the waves move" CHAPTER 04_sine_waves GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --set waves.plot=off
    OTHER_ARGS --headless --size 320x180 --time 3 --set waves.plot=off
    CHECK "shot differs 228,104,72,72 other 228,104,72,72 3")
# The course paper's waves at t = 2 s, scale 2 (x' = 2x): W3 = 0.05 (sin(2 - x') + 2)^3 and the sum
# W1 + W2 + W3, worked out by hand (docs/04_sine_waves.md). At 640x360 the plot frame is
# left 414, top 26, 220 x 86 pixels (common/core/slices.cpp: panels of 144 with a margin of 6;
# the plot 3/4 of two of them wide and 3/5 of one high, in the top right corner, 20 pixels
# down for its title), x from -4 to 4 m, values from -0.05 (W2's least) to 1.5 (the sum's
# range). One pixel is 0.018 of value: the tolerance is two.
# The points: W3's crests (sin(2 - 2x) = 1: x = 0.2146 and 0.2146 - pi) and two flanks, where
# the sum and W3 lie at least two pixels apart.
foreach(curve "sum;255,255,255;-2.927=1.40089;-2=0.36234;0=1.32095;0.2146=1.47298"
              "W3;100,150,255;-2.927=1.35000;-2=0.25468;0=1.23122;0.2146=1.35000")
    list(POP_FRONT curve name colour)
    water_probe_test(NAME "04 the plot shows ${name} where the waves are" CHAPTER 04_sine_waves
        ARGS --headless --size 640x360 --time 2 --set waves.slicePanel=off
        PROBE plot_probe 414 26 220 86 -4 4 -0.05 1.5 ${colour} 0.036 ${curve})
endforeach()

# Chapter 05: the normal view read back at pool points and compared with the C++ twins.
foreach(method threePoint forward central)
    water_probe_test(NAME "05 the ${method} normals shown are the C++ twin's" CHAPTER 05_wave_normals
        ARGS --headless --size 640x360 --time 2 --view top --set normals.view=normals
             --set normals.method=${method}
        PROBE normal_probe ${method} -2.5,-3 -3,1 0,-3 2.5,2.8 -1,2.5 3,-0.5 0.2,0.3)
endforeach()
water_cli_test(NAME "05 unknown method" CHAPTER 05_wave_normals EXIT 2
    OUTPUT "normals.method.*threePoint\\|forward\\|central\\|analytic" ARGS --headless --set normals.method=sobel)
water_cli_test(NAME "05 step of zero" CHAPTER 05_wave_normals EXIT 2
    OUTPUT "normals.step.*0.25..8" ARGS --headless --set normals.step=0)
# The three methods draw different water; the error view is black where the estimate is exact.
foreach(other forward central)
    water_cli_test(NAME "05 ${other} is not threePoint" CHAPTER 05_wave_normals GL EXIT 0
        ARGS --headless --size 320x180 --time 2 --view top --set normals.view=normals
        OTHER_ARGS --headless --size 320x180 --time 2 --view top --set normals.view=normals
                   --set normals.method=${other}
        CHECK "shot differs 100,40,120,100 other 100,40,120,100 1")
endforeach()
# (3 levels of red at errorScale 5 are 0.06 degrees: float rounding in acos near 1.)
water_cli_test(NAME "05 the analytic normal has no error" CHAPTER 05_wave_normals GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --view top --set normals.view=error
         --set normals.method=analytic --set waves.weight=1
    CHECK "shot color 95,75,60,35 0,0,0 3")
water_cli_test(NAME "05 threePoint has an error" CHAPTER 05_wave_normals GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --view top --set normals.view=error
         --set waves.weight=1 --set normals.errorScale=1
    OTHER_ARGS --headless --size 320x180 --time 2 --view top --set normals.view=error
         --set waves.weight=1 --set normals.errorScale=1 --set normals.method=analytic
    CHECK "shot differs 95,75,60,35 other 95,75,60,35 5")

# Chapter 06: the Fresnel weight read back at known angles on flat water, above (1 -> 1.333:
# 0.026 at 50 degrees to 0.19 at 73) and below (1.333 -> 1: 0.02 at 25 degrees, 0.39 at 47.6,
# 1 past the critical angle of 48.6: Snell's window); the eyes and targets are the views above
# and up (chapters/02_reflection_refraction/pool_scene.cpp, chapters/05_wave_normals/lit_waves.cpp).
water_probe_test(NAME "06 Fresnel above: the reflection grows towards grazing" CHAPTER 06_fresnel_fog
    ARGS --headless --size 640x360 --time 2 --set fresnel.view=weight --set waves.height=0
    PROBE fresnel_probe -0.8,3.4,7.2 0.2,-0.6,-0.5 1.333 0.5,-3 -2,1 2.5,2.5 0,3.2 -3,-3.5)
water_probe_test(NAME "06 Fresnel below: Snell's window ends at 48.6 degrees" CHAPTER 06_fresnel_fog
    ARGS --headless --size 640x360 --time 2 --view up --set fresnel.view=weight
         --set waves.height=0
    PROBE fresnel_probe -0.6,-1.75,1.6 -0.8,0,0.9 1.333 -0.8,0.9 -1.7,0.4 0.3,0 -1.2,-0.4 0.6,-0.2)
water_cli_test(NAME "06 ior below 1" CHAPTER 06_fresnel_fog EXIT 2
    OUTPUT "water.ior.*a number in 1..2.5" ARGS --headless --set water.ior=0.9)
water_cli_test(NAME "06 unknown Fresnel model" CHAPTER 06_fresnel_fog EXIT 2
    OUTPUT "fresnel.model.*schlick\\|exact\\|constant\\|textbook" ARGS --headless --set fresnel.model=cook)
water_cli_test(NAME "06 unknown fog" CHAPTER 06_fresnel_fog EXIT 2
    OUTPUT "fog.model.*off\\|linear\\|exp\\|exp2" ARGS --headless --set fog.model=smoke)
# Without the depth check, the moved refraction lookups find what stands in front of the surface
# (the far wall and the pearl above the water line, which the refraction pass keeps up to the
# clip overlap) and smear it into the water; with it they do not: the pictures differ there.
water_cli_test(NAME "06 the distortion keeps objects in front out of the refraction"
    CHAPTER 06_fresnel_fog GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --set fresnel.plot=off --set distortion.fade=off --set normals.strength=4
         --set distortion.strength=0.1
    OTHER_ARGS --headless --size 320x180 --time 2 --set fresnel.plot=off
               --set distortion.strength=0.1 --set normals.strength=4
    CHECK "shot differs 185,60,40,30 other 185,60,40,30 1")
# The fog: the horizon is the fog colour (0.78, 0.74, 0.88) = (199, 189, 224).
water_cli_test(NAME "06 the horizon fades into the fog" CHAPTER 06_fresnel_fog GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --set fresnel.plot=off
    CHECK "shot color 0,12,40,4 199,189,224 12")

# Chapter 07: the volume loops in time (every phi a whole number, in the default pool waves as in
# the course paper's): one period (2 pi s) later, the same picture, objects included when they
# follow the surface. (It measures 0; a loop one slice short per period, D/(D - 1) too fast,
# measures 0.39.)
water_cli_test(NAME "07 a period later, the same water" CHAPTER 07_animated_water GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --set float.model=follow
    OTHER_ARGS --headless --size 320x180 --time 8.2831853 --set float.model=follow
    CHECK "shot same all other all 0.05")
water_cli_test(NAME "07 the water moves" CHAPTER 07_animated_water GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --set fresnel.plot=off
    OTHER_ARGS --headless --size 320x180 --time 2.5 --set fresnel.plot=off
    CHECK "shot differs 60,40,200,70 other 60,40,200,70 2")
# animation.speed 2 at t = 1 is speed 1 at t = 2 (the objects follow the surface).
water_cli_test(NAME "07 speed 2 is twice the time" CHAPTER 07_animated_water GL EXIT 0
    ARGS --headless --size 320x180 --time 1 --set animation.speed=2 --set float.model=follow
    OTHER_ARGS --headless --size 320x180 --time 2 --set float.model=follow
    CHECK "shot same all other all 0.05")
# The sun through the waves lights the floor differently from the straight sun of chapter 06.
water_cli_test(NAME "07 the floor is lit through the waves" CHAPTER 07_animated_water GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --view below --set fresnel.plot=off
    OTHER_ARGS --headless --size 320x180 --time 2 --view below --set fresnel.plot=off
               --set sunlight.refracted=off
    CHECK "shot differs 0,130,320,50 other 0,130,320,50 2")
# The ball's waterline in the picture is where the CPU's water meets the CPU's ball.
water_probe_test(NAME "07 the ball's waterline is where the water is" CHAPTER 07_animated_water
    ARGS --headless --size 640x360 --time 2 --view surface --set float.model=follow
         --set fresnel.view=weight
    PROBE waterline_probe)
water_cli_test(NAME "07 unknown float model" CHAPTER 07_animated_water EXIT 2
    OUTPUT "float.model.*follow\\|buoyancy" ARGS --headless --set float.model=sink)
water_cli_test(NAME "07 speed below 0" CHAPTER 07_animated_water EXIT 2
    OUTPUT "animation.speed.*0..4" ARGS --headless --set animation.speed=-1)
# With the volume repeated across the pool, the CPU's windows lie elsewhere in it (they threw
# "lies in no window" when placed as if noise.tiles were 1).
# They show where they float (the ball, the box and the ring on the water), and nothing else
# changes in front of the pool.
water_cli_test(NAME "07 the objects float on tiled noise" CHAPTER 07_animated_water GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --set noise.tiles=2.5
    OTHER_ARGS --headless --size 320x180 --time 2 --set noise.tiles=2.5 --set float.objects=off
    CHECK "shot differs 88,60,112,50 other 88,60,112,50 3"
          "shot same 0,130,320,50 other 0,130,320,50 0")

# The zoom is at most the volume's size, and --list-params shows the zoom that is used (it
# showed 256 while 16 was used).
water_cli_test(NAME "03 a zoom above the volume's size is refused" CHAPTER 03_noise EXIT 2
    OUTPUT "'--set noise.zoom=256'.*noise.zoom: expected a whole number in 1..16"
    ARGS --headless --set noise.size=16 --set noise.zoom=256)
water_cli_test(NAME "03 a smaller volume brings the zoom down with it" CHAPTER 03_noise EXIT 0
    OUTPUT "noise.size +16 .*noise.zoom +16 +1..16"
    ARGS --headless --set noise.zoom=256 --set noise.size=16 --list-params)

# Any finite --time is the frame of its place in the loop: the time is wrapped before it becomes
# a float (a time above the float maximum, or time times speed, became inf, then NaN: black
# water, and chapter 07's floating objects read the heights at a NaN texel and crashed). The
# wrapped times are fmod(T, 2 pi) in double precision, as the chapter computes them; with the
# objects resting on the surface (follow) the pictures are the same to the byte.
water_cli_test(NAME "07 --time 1e300 is the water of 5.5597... s" CHAPTER 07_animated_water GL
    EXIT 0 ARGS --headless --size 160x90 --time 1e300 --set float.model=follow
    OTHER_ARGS --headless --size 160x90 --time 5.559758606652565 --set float.model=follow
    CHECK "shot same all other all 0" "shot fewdark all 2 0")
water_cli_test(NAME "07 --time 1e38 at speed 4 is the water of 2.4673... s" CHAPTER 07_animated_water
    GL EXIT 0 ARGS --headless --size 160x90 --time 1e38 --set animation.speed=4 --set float.model=follow
    OTHER_ARGS --headless --size 160x90 --time 2.467338000684947 --set float.model=follow
    CHECK "shot same all other all 0")
water_cli_test(NAME "08 --time 1e39 with buoyancy renders" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 160x90 --time 1e39 CHECK "shot fewdark all 2 0")
water_cli_test(NAME "08 --time 1.7e308 at speed 4 renders" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 160x90 --time 1.7e308 --set animation.speed=4
    CHECK "shot fewdark all 2 0")
water_cli_test(NAME "04 --time 1e300 is the water of 5.5597... s" CHAPTER 04_sine_waves GL EXIT 0
    ARGS --headless --size 160x90 --time 1e300 --set waves.plot=off
    OTHER_ARGS --headless --size 160x90 --time 5.559758606652565 --set waves.plot=off
    CHECK "shot same all other all 0" "shot fewdark all 2 0")
# Chapter 01's light circles once in 360 / 30 = 12 s: 1e300 s is a whole number of turns.
water_cli_test(NAME "01 --time 1e300 is the light of 0 s" GL EXIT 0
    ARGS --headless --size 160x90 --time 1e300 OTHER_ARGS --headless --size 160x90 --time 0
    CHECK "shot same all other all 0")

# Chapter 08: the bands' plot (caustics.plot) shows lightBand = (1 - |sin 2 pi n|)^s against
# the noise value n in 0..1, worked out by hand: the paper's s = 4 (white) and the one in use
# (orange, here s = 2). In the corner's first place (common/core/plot.cpp, 414 26 220 x 86 at
# 640x360), a pixel is 0.012 of value: the tolerance is two. At n = 0.05 and 0.45 (sin = 0.309)
# and 0.1 and 0.9 (sin = 0.588) the two curves lie far apart.
foreach(curve "paper;255,255,255;0.05=0.22797;0.1=0.02887;0.45=0.22797;0.9=0.02887"
              "in use;255,150,60;0.05=0.47746;0.1=0.16992;0.45=0.47746;0.9=0.16992")
    list(POP_FRONT curve name colour)
    water_probe_test(NAME "08 the bands' plot shows ${name} by hand" CHAPTER 08_caustics
        ARGS --headless --size 640x360 --time 2 --set caustics.plot=on --set caustics.sharpness=2
        PROBE plot_probe 414 26 220 86 0 1 0 1 ${colour} 0.025 ${curve})
endforeach()
# (At the default sharpness the curve in use, drawn last, lies over the paper's.)
water_probe_test(NAME "08 the bands' plot goes under F's" CHAPTER 08_caustics
    ARGS --headless --size 640x360 --time 2 --set caustics.plot=on --set fresnel.plot=on
    PROBE plot_probe 414 142 220 86 0 1 0 1 255,150,60 0.025 0.05=0.22797 0.1=0.02887)

# Chapter 08: the dive through the surface, at the crossing (the camera exactly at the water's
# height at t = 3, and a hair above and below): no OpenGL error (a headless run stops at the
# first one), and no pixel left black (a hole, or a NaN written as 0).
foreach(t 2.999 3 3.001)
    water_cli_test(NAME "08 the dive at t = ${t} renders cleanly" CHAPTER 08_caustics GL EXIT 0
        ARGS --headless --size 320x180 --view dive --time ${t}
        CHECK "shot fewdark all 2 0")
endforeach()
# The deck's slabs share their edges' ends: no pixel of the clear colour between them (a
# T-junction left one at 640x360, where the sky, cut off below the deck's horizon, is not).
water_cli_test(NAME "05 the deck has no crack" CHAPTER 05_wave_normals GL EXIT 0
    ARGS --headless --size 640x360 --time 2 --view above
    CHECK "shot fewdark all 2 0")
# A hair below the plane, a coarse grid puts a trough under the camera: past it the camera
# looks into the air, where the sky must be drawn (it was the clear colour, 232 black pixels).
water_cli_test(NAME "08 the dive past a trough shows the sky" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 320x180 --view dive --time 3.001 --set waves.grid=16
    CHECK "shot fewdark all 2 0")
# The bands and the photons are different light; both move with the waves.
water_cli_test(NAME "08 photons are not bands" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --view below
    OTHER_ARGS --headless --size 320x180 --time 2 --view below --set caustics.model=bands
    CHECK "shot differs 0,120,320,60 other 0,120,320,60 2")
water_cli_test(NAME "08 the caustics move" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --view below --set caustics.model=photons
    OTHER_ARGS --headless --size 320x180 --time 2.3 --view below --set caustics.model=photons
    CHECK "shot differs 0,120,320,60 other 0,120,320,60 2")
# The comparison: its left half is the bands' picture, its right half the photons' (below
# the labels, and but for the 8 columns each side of the seam: the anti-aliasing that smooths
# the whole frame looks that far along an edge, across the seam).
water_cli_test(NAME "08 the comparison's halves" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --view below --set caustics.compare=on
    OTHER_ARGS --headless --size 320x180 --time 2 --view below --set caustics.model=bands
    CHECK "shot same 0,26,152,154 other 0,26,152,154 0")
# The complete scene read as a pool, at 960x540 and --time 2 (the frame a student first sees,
# as chapter 08's defaults draw it). From the top: no broad stripes over the pool (the standard
# deviation of the pool's column means). Below: a sunlit pool, not murky teal (mean luminance).
# The caustics show: against caustics.intensity=0 (flat water's even light), a share of each
# view changes by more than 8 levels. Twice the light gathered, with nothing absorbed on the
# way: the floor does not turn red (the light is multiplied, never made negative).
water_cli_test(NAME "08 from the top, no stripes over the pool" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 960x540 --time 2 --view top
    CHECK "shot stripes 280,80,400,400 12")
# The tiles read through the waves: the floor's horizontal grout lines, averaged along each
# row, still peak at the pitch they have under flat water (measured 38.3 times the power around
# it over the pool, with the passes' half-way mip bias; 20.2 without a bias).
water_cli_test(NAME "08 from the top, the tile grid shows through the waves" CHAPTER 08_caustics
    GL EXIT 0
    ARGS --headless --size 960x540 --time 2 --view top
    OTHER_ARGS --headless --size 960x540 --time 2 --view top --set waves.height=0
    CHECK "shot grid 280,80,400,400 other rows 25")
water_cli_test(NAME "08 below, a sunlit pool" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 960x540 --time 2 --view below
    CHECK "shot luminance 0,0,960,540 80")
foreach(view_share above:0.06 top:0.20 below:0.35)
    string(REPLACE ":" ";" pair "${view_share}")
    list(GET pair 0 view)
    list(GET pair 1 share)
    water_cli_test(NAME "08 the caustics show, ${view}" CHAPTER 08_caustics GL EXIT 0
        ARGS --headless --size 960x540 --time 2 --view ${view}
        OTHER_ARGS --headless --size 960x540 --time 2 --view ${view}
            --set caustics.intensity=0
        CHECK "shot changed 0,0,960,540 other 8 ${share}")
endforeach()
water_cli_test(NAME "08 twice the gathered light turns no floor red" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 960x540 --time 2 --view below --set caustics.intensity=2
        --set underwater.model=off
    OTHER_ARGS --headless --size 960x540 --time 2 --view below --set caustics.intensity=0
        --set underwater.model=off
    CHECK "shot newred 0,400,960,140 other 0")
water_cli_test(NAME "08 the comparison's right half" CHAPTER 08_caustics GL EXIT 0
    ARGS --headless --size 320x180 --time 2 --view below --set caustics.compare=on
    OTHER_ARGS --headless --size 320x180 --time 2 --view below --set caustics.model=photons
    CHECK "shot same 168,26,152,154 other 168,26,152,154 0")
water_cli_test(NAME "08 unknown caustics model" CHAPTER 08_caustics EXIT 2
    OUTPUT "caustics.model.*bands\\|photons" ARGS --headless --set caustics.model=rays)
water_cli_test(NAME "08 resolution not a power of two" CHAPTER 08_caustics EXIT 2
    OUTPUT "caustics.resolution.*power of two" ARGS --headless --set caustics.resolution=300)

# The code is formatted by the repository's .clang-format (where clang-format is installed).
find_program(WATER_CLANG_FORMAT NAMES clang-format clang-format-14 clang-format-15)
if(WATER_CLANG_FORMAT)
    file(GLOB_RECURSE water_sources CONFIGURE_DEPENDS
        ${PROJECT_SOURCE_DIR}/common/*.cpp ${PROJECT_SOURCE_DIR}/common/*.hpp
        ${PROJECT_SOURCE_DIR}/chapters/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.cpp
        ${PROJECT_SOURCE_DIR}/tools/*.cpp
        ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp)
    add_test(NAME "style: clang-format"
        COMMAND ${WATER_CLANG_FORMAT} --dry-run --Werror ${water_sources})
    set_tests_properties("style: clang-format" PROPERTIES LABELS unit)
endif()

# A shader that is missing, or that does not compile: status 1 and the file (and line) named.
function(water_shader_fault_test name chapter file mode expect)
    add_test(NAME "cli: ${name}"
        COMMAND ${CMAKE_COMMAND}
            -DCHAPTER=$<TARGET_FILE:ch${chapter}>
            -DSHADERS=${WATER_SHADER_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/shader_faults/${mode}_${chapter}
            -DFILE=${file} -DMODE=${mode} "-DEXPECT_OUTPUT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/shader_fault_test.cmake)
    set_tests_properties("cli: ${name}" PROPERTIES LABELS "cli;gl")
endfunction()
water_shader_fault_test("missing shader names its path" 01_ads_lighting
    01_ads_lighting/object.frag missing "shader_faults/missing_01_ads_lighting/01_ads_lighting/object.frag: cannot read")
water_shader_fault_test("compile error names file and line" 01_ads_lighting
    01_ads_lighting/object.frag broken "01_ads_lighting/object.frag:3: error")
# A uniform misspelt on either side does not fail silently (common/gl/uniform_check.hpp): with
# water.tintStrength spelt tintStrengh in the GLSL, chapter 02 names both ends, once each.
add_test(NAME "cli: a misspelt uniform is named on stderr"
    COMMAND ${CMAKE_COMMAND}
        -DCHAPTER=$<TARGET_FILE:ch02_reflection_refraction> -DMODE=misspelt
        -DSHADERS=${WATER_SHADER_DIR}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/uniform_warning/misspelt
        -DFROM=tintStrength -DTO=tintStrengh
        "-DEXPECT=ch02_reflection_refraction: warning: parameter 'water\\.tintStrength' is a uniform in none of the chapter's programs \\(is its name misspelt here or in the GLSL\\?\\);ch02_reflection_refraction: warning: uniform 'water\\.tintStrengh' of [^ ]+/params\\.glsl is set by no parameter \\(is its name misspelt here or in the parameter's declaration\\?\\)"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/uniform_warning_test.cmake)
set_tests_properties("cli: a misspelt uniform is named on stderr" PROPERTIES LABELS "cli;gl")
# ... and no chapter warns as it is, in any of its views.
foreach(chapter IN LISTS water_chapters)
    add_test(NAME "cli: ${chapter} sets every uniform, in every view"
        COMMAND ${CMAKE_COMMAND} -DCHAPTER=$<TARGET_FILE:ch${chapter}> -DMODE=silent
            -P ${CMAKE_CURRENT_SOURCE_DIR}/uniform_warning_test.cmake)
    set_tests_properties("cli: ${chapter} sets every uniform, in every view"
        PROPERTIES LABELS "cli;gl")
endforeach()
water_shader_fault_test("error in an included file names that file" 02_reflection_refraction
    02_reflection_refraction/water.glsl broken "02_reflection_refraction/water.glsl:3: error")

# A shader made hostile (it crashed the loader): status 1 and a short message naming the file.
function(water_shader_hostile_test name mode max_lines expect)
    add_test(NAME "cli: ${name}"
        COMMAND ${CMAKE_COMMAND}
            -DCHAPTER=$<TARGET_FILE:ch01_ads_lighting>
            -DSHADERS=${WATER_SHADER_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/shader_hostile/${mode}
            -DFILE=01_ads_lighting/object.frag -DMODE=${mode} -DMAX_LINES=${max_lines}
            "-DEXPECT_OUTPUT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/shader_hostile_test.cmake)
    set_tests_properties("cli: ${name}" PROPERTIES LABELS "cli;gl")
endfunction()
# The compile error: "compiling ... failed:", the driver's error cut short, an empty line.
water_shader_hostile_test("100 000 spaces and a 200 000-character identifier" long_lines 3
    "shader_hostile/long_lines/01_ads_lighting/object.frag:3: error: [^\n]*more characters\\)")
water_shader_hostile_test("a shader over the size limit names the file" oversize 1
    "^ch01_ads_lighting: [^\n]*shader_hostile/oversize/01_ads_lighting/object.frag: shader file is larger than the loader's limit of 1 MiB\n$")
water_shader_hostile_test("an include of a folder names the folder" folder 1
    "^ch01_ads_lighting: [^\n]*shader_hostile/folder/common: cannot read shader file: it is a folder, not a file \\(included from [^\n]*/folder/01_ads_lighting/object.frag:2\\)\n$")

# --screenshot onto a symbolic link, a FIFO or /dev/null (a device: the tests run as root in CI,
# where renaming over it would succeed) is refused before any window opens: status 1, the node
# left as it was.
foreach(kind symlink fifo device)
    add_test(NAME "cli: screenshot onto a ${kind} is refused"
        COMMAND ${CMAKE_COMMAND}
            -DCHAPTER=$<TARGET_FILE:ch01_ads_lighting>
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/screenshot_refused/${kind}
            -DKIND=${kind}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_refused_test.cmake)
    set_tests_properties("cli: screenshot onto a ${kind} is refused" PROPERTIES LABELS cli)
endforeach()

# The default timeout for every test above that has none of its own.
get_property(water_tests DIRECTORY PROPERTY TESTS)
foreach(test IN LISTS water_tests)
    if(NOT TEST "${test}")
        continue()  # a piece of a name with a ';' in it (such a test sets its own timeout)
    endif()
    get_test_property("${test}" TIMEOUT timeout)
    if(NOT timeout)
        set_tests_properties("${test}" PROPERTIES TIMEOUT ${WATER_TEST_TIMEOUT})
    endif()
endforeach()
