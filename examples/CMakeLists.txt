add_executable(platen_compression platen_compression/platen_compression.cpp)
target_link_libraries(platen_compression PRIVATE wedge_dem)
if(WEDGE_BUILD_TESTS)
  # The default example runs in CI (a smaller specimen) so that it cannot rot.
  add_test(NAME example_platen_compression COMMAND platen_compression --particles 600)
  set_tests_properties(example_platen_compression PROPERTIES LABELS "regression;dem")
endif()
