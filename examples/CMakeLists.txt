# One compiled example per public entry point, named after it; each checks its own result against
# a value from the paper or an independent computation and exits 1 if it does not hold. The test
# suite builds and runs them all (ctest label "examples").
function(cubemono_example name)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE ${ARGN})
  set_target_properties(example_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  add_test(NAME example:${name} COMMAND example_${name})
  set_tests_properties(example:${name} PROPERTIES LABELS examples)
endfunction()

cubemono_example(branching cubemono::branching)
cubemono_example(character_table cubemono::character_table)
cubemono_example(gauge_field cubemono::gauge_field)
cubemono_example(gauge_rotations cubemono::gauge_rotation)
cubemono_example(spectrum cubemono::spectrum)
cubemono_example(cross_check cubemono::cross_check)
cubemono_example(oracle cubemono::oracle)
cubemono_example(certificates cubemono::certificates cubemono::checker)
