# tests/layout: the module dependency direction (STYLE.md, docs/ARCHITECTURE.md "Dependencies")
# checked on the sources' #include lines, and a proof that the check catches a planted
# violation of each rule.
add_test(NAME layout_dependency_direction
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_dependencies.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layout_check_catches_planted_includes
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_check_dependencies.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/check_dependencies.sh)
set_tests_properties(layout_dependency_direction layout_check_catches_planted_includes
  PROPERTIES LABELS unit)
