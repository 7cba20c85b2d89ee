water_add_lesson(03 BUILDS_ON 02
    MATH noise.cpp fast_noise.cpp noise_threads.cpp half_float.cpp nrrd.cpp volume_sampler.cpp
    GL noise_texture.cpp noisy_water.cpp)
target_link_libraries(lesson03_math PUBLIC Threads::Threads)
water_add_chapter(03_noise)
