# Shared test helpers: golden images with diff output, the list of golden scenes.
add_library(facet_test_support STATIC image_compare.cpp golden_scenes.cpp)
target_include_directories(facet_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(facet_test_support PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FACET_CORPUS_DIR="${FACET_CORPUS_DIR}")
target_link_libraries(facet_test_support PUBLIC facet_raster facet_formats GTest::gtest)

# Command lines parsed as `facet` parses them (tests/support/parse_args.h): the one test file
# that includes CLI11.
add_library(facet_test_cli STATIC parse_args.cpp)
target_link_libraries(facet_test_cli PUBLIC facet_cli)
