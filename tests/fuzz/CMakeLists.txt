# tests/fuzz: libFuzzer targets (FACET_FUZZ=ON, clang). The libraries are built with
# -fsanitize=fuzzer-no-link,address,undefined (facet_options); the targets link libFuzzer.
# ctest label "fuzz": a bounded run on the seed corpus in tests/data/. New inputs found go to
# the build directory, never into the source tree.
set(FACET_FUZZ_SECONDS 30 CACHE STRING "Seconds each ctest fuzz run lasts")

function(facet_add_fuzzer name seeds)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE facet_formats)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus")
  file(MAKE_DIRECTORY "${work}")
  add_test(NAME ${name}
    COMMAND ${name} -max_total_time=${FACET_FUZZ_SECONDS} -rss_limit_mb=2048 -max_len=65536
            -timeout=10 "${work}" "${seeds}")
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

facet_add_fuzzer(fuzz_stl "${PROJECT_SOURCE_DIR}/tests/data/stl")
facet_add_fuzzer(fuzz_vrml "${PROJECT_SOURCE_DIR}/tests/data/vrml")
