water_add_lesson(08 BUILDS_ON 07 MATH caustics.cpp sun_shadows.cpp GL caustic_water.cpp shadow_map.cpp)
water_add_chapter(08_caustics)
