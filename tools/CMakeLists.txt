# The project's own small tools, built into bin/ with the chapters.
#   image_compose   frames side by side under a label bar, crops, differences, the compare-mode
#                   check (scripts/compare.sh and the tests use it)
#   docs_figures    the pages' drawn figures (SVG) from the chapters' math
add_executable(image_compose image_compose.cpp)
target_link_libraries(image_compose PRIVATE water_core water_warnings)
add_executable(docs_figures docs_figures.cpp)
target_link_libraries(docs_figures PRIVATE lesson02 lesson08_math water_warnings)
#   light_ramps     the figure of docs/01_ads_lighting.md on linear light (scripts/render-docs.sh)
add_executable(light_ramps light_ramps.cpp)
target_link_libraries(light_ramps PRIVATE water_core water_warnings)
