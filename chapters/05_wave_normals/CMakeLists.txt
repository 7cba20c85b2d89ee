water_add_lesson(05 BUILDS_ON 04 MATH height_normals.cpp GL lit_waves.cpp)
water_add_chapter(05_wave_normals)
