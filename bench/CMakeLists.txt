# Benchmarks (Google Benchmark). Figures are ratios against a baseline measured in the same run.
find_package(benchmark REQUIRED)
# bench_raster: facet frames, and Mesa llvmpipe frames of the same scenes (FACET_MESA).
# bench_stl: STL parsing and welding.
# bench_vrml: VRML97 parsing and loading.
# (targets are added by the raster/conformance and formats work)
add_executable(bench_stl bench_stl.cpp)
target_link_libraries(bench_stl PRIVATE facet_formats benchmark::benchmark benchmark::benchmark_main)
# bench_vrml: VRML97 parse and whole-load throughput, peak heap against the mesh produced.
add_executable(bench_vrml bench_vrml.cpp)
target_link_libraries(bench_vrml PRIVATE facet_formats benchmark::benchmark benchmark::benchmark_main)
# write_bench_models: the same generated models as files, for process_bench.sh (whole process).
add_executable(write_bench_models write_bench_models.cpp)
target_link_libraries(write_bench_models PRIVATE facet_formats)

# bench_raster (tests/conformance work): facet vs Mesa llvmpipe frame times, same run.
if(TARGET facet_osmesa_reference)
  add_executable(bench_raster bench_raster.cpp)
  target_link_libraries(bench_raster PRIVATE facet_raster facet_test_scenes facet_osmesa_reference
    benchmark::benchmark)
endif()

# bench_output: PNG encoding and framebuffer first touch, beside stb_image_write and std::vector.
add_executable(bench_output bench_output.cpp)
target_link_libraries(bench_output PRIVATE facet_formats facet_raster stb benchmark::benchmark
  benchmark::benchmark_main)
target_include_directories(bench_output PRIVATE ${STB_INCLUDE_DIR})

# bench_measure: facet view's measure-mode snap over 1,000,000 vertices.
add_executable(bench_measure bench_measure.cpp)
target_link_libraries(bench_measure PRIVATE facet_viewer benchmark::benchmark)
# bench_view: `facet view` during a drag (frontends/window: session, render thread, coarse mesh)
# over the sphere of tests/reference/test_scenes.h; needs the window library (SDL2) and the
# test scenes (FACET_MESA).
if(TARGET facet_window AND TARGET facet_test_scenes)
  add_executable(bench_view bench_view.cpp)
  target_link_libraries(bench_view PRIVATE facet_window facet_test_scenes benchmark::benchmark)
endif()
# bench_check: `facet check` on the 1M-facet torus (bench/bench_models.h); bench/check_vs_admesh.sh
# compares it with admesh --exact on the same file in the same run.
add_executable(bench_check bench_check.cpp)
target_link_libraries(bench_check PRIVATE facet_formats benchmark::benchmark)
