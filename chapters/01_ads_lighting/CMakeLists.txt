water_add_lesson(01 MATH lighting.cpp GL lit_objects.cpp object_uniforms.cpp)
water_add_chapter(01_ads_lighting)
