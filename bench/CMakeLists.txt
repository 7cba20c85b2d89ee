# Benchmarks: measured speed, reported as ratios against a reference timed in the same run.

# The noise volume: the literal reference (tests/noise_reference.hpp) against the fast
# generator in chapters/03_noise/fast_noise.hpp (and the lesson, noise.cpp). Built at -O2, the
# optimisation level of the figures on docs/performance.md.
add_executable(bench_noise bench_noise.cpp)
target_link_libraries(bench_noise PRIVATE lesson03_math water_warnings)
target_compile_options(bench_noise PRIVATE -O2)

# The height volume of chapter 04: the literal reference (tests/waves_reference.hpp) against
# fillWaveVolume in chapters/04_sine_waves/waves.cpp.
add_executable(bench_waves bench_waves.cpp)
target_link_libraries(bench_waves PRIVATE lesson04_math water_warnings)
target_compile_options(bench_waves PRIVATE -O2)
