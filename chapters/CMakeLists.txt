# The chapters, in order: each folder's lesson libraries stand on the chapter before it.
add_subdirectory(01_ads_lighting)
add_subdirectory(02_reflection_refraction)
add_subdirectory(03_noise)
add_subdirectory(04_sine_waves)
add_subdirectory(05_wave_normals)
add_subdirectory(06_fresnel_fog)
add_subdirectory(07_animated_water)
add_subdirectory(08_caustics)
