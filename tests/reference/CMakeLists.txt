# tests/reference: the Mesa (OSMesa) reference renderer and the scene generators that the
# conformance tests (tests/conformance) and the benchmarks (bench/bench_raster) share.
# GLOBAL: tests/conformance links Mesa's GL directly too (Dear ImGui's OpenGL 2 back end).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)

# Meshes, draw lists and the facet side of drawing them (no Mesa).
add_library(facet_test_scenes STATIC test_scenes.cpp)
target_include_directories(facet_test_scenes PUBLIC ${PROJECT_SOURCE_DIR})
# facet_viewer: the material presets (frontends/viewer/materials.h), one table for the program and tests.
target_link_libraries(facet_test_scenes PUBLIC facet_raster PRIVATE facet_viewer)

add_library(facet_osmesa_reference STATIC osmesa_renderer.cpp)
target_include_directories(facet_osmesa_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(facet_osmesa_reference PUBLIC facet_test_scenes PRIVATE PkgConfig::OSMESA)
