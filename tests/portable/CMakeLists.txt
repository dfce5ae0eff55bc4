# tests/portable: facet_render_scenes, the golden scenes at 1, 2 and 8 threads into a folder of
# PNGs, for scripts/test.sh's portable stage (PNG bytes compared across -march levels,
# compilers and thread counts). Not a ctest test: the comparison needs several builds.
add_executable(facet_render_scenes render_scenes.cpp)
target_link_libraries(facet_render_scenes PRIVATE facet_cli facet_test_support)
