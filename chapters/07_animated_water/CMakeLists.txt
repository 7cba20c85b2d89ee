water_add_lesson(07 BUILDS_ON 06
    MATH floating.cpp height_windows.cpp underwater_light.cpp
    GL floating_objects.cpp animated_water.cpp)
water_add_chapter(07_animated_water)
