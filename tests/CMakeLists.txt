# Tests: one GoogleTest binary per module, ctest labels:
#   unit        - the project's own tests, need nothing outside the repository
#   corpus      - read ../shared/corpus (skipped loudly when it is absent)
#   conformance - compare against Mesa (OSMesa, llvmpipe)
#   fuzz        - bounded libFuzzer runs (FACET_FUZZ builds only)
#   window      - `facet view` in a real X window on Xvfb (tests/window)
find_package(GTest REQUIRED)
include(GoogleTest)

set(FACET_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The project's shared/ folder")
set(FACET_CORPUS_DIR "${FACET_SHARED_DIR}/corpus")
if(EXISTS "${FACET_CORPUS_DIR}/MANIFEST.tsv")
  set(FACET_HAVE_CORPUS ON)
else()
  set(FACET_HAVE_CORPUS OFF)
  message(WARNING "${FACET_CORPUS_DIR} not found: the 'corpus' tests are SKIPPED")
endif()

# facet_add_gtest(NAME LABEL SOURCES... LIBS ...): one test binary, every TEST its own ctest test.
function(facet_add_gtest name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} facet_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FACET_CORPUS_DIR="${FACET_CORPUS_DIR}"
    FACET_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# A corpus test binary when ../shared is there; a loud skip when it is not.
function(facet_add_corpus_gtest name)
  if(FACET_HAVE_CORPUS)
    facet_add_gtest(${name} corpus ${ARGN})
  else()
    # Exit code 77 makes ctest count it as "Skipped", not "Passed".
    add_test(NAME ${name}_SKIPPED COMMAND sh -c
      "echo 'SKIPPED: ${FACET_CORPUS_DIR} not found; the corpus tests of ${name} did not run'; exit 77")
    set_tests_properties(${name}_SKIPPED PROPERTIES LABELS corpus SKIP_RETURN_CODE 77)
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(layout)
add_subdirectory(raster)
add_subdirectory(formats)
add_subdirectory(frontends)
add_subdirectory(portable)
add_subdirectory(window)
if(FACET_MESA AND NOT FACET_FUZZ)
  add_subdirectory(reference)
  add_subdirectory(conformance)
endif()
if(FACET_FUZZ)
  add_subdirectory(fuzz)
endif()
