water_add_lesson(04 BUILDS_ON 03
    MATH waves.cpp wave_settings.cpp wave_plot.cpp
    GL sine_wave_water.cpp wave_texture.cpp)
water_add_chapter(04_sine_waves)
