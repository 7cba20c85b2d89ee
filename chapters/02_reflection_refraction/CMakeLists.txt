water_add_lesson(02 BUILDS_ON 01 MATH water_math.cpp GL pool_scene.cpp pool_water.cpp)
water_add_chapter(02_reflection_refraction)
