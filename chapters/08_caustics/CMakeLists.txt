water_add_lesson(08 BUILDS_ON 07 MATH caustics.cpp GL caustic_water.cpp)
water_add_chapter(08_caustics)
