water_add_lesson(06 BUILDS_ON 05 MATH optics.cpp fog.cpp GL optical_water.cpp)
water_add_chapter(06_fresnel_fog)
