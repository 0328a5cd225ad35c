add_executable(platen_compression platen_compression/platen_compression.cpp)
target_link_libraries(platen_compression PRIVATE wedge_coupling wedge_packing)
if(WEDGE_BUILD_TESTS)
  # The default example runs in CI (a smaller specimen) so that it cannot rot.
  add_test(NAME example_platen_compression COMMAND platen_compression --particles 600)
  set_tests_properties(example_platen_compression PROPERTIES LABELS "regression;dem")
endif()
if(WEDGE_BUILD_TESTS)
  # The wedge triaxial example through the command line, shortened to 0.5% axial strain on one
  # thread; the program fails (non-zero exit) if consolidation does not reach sigma_3.  Each
  # run replaces the previous one's results (--overwrite).
  add_test(NAME example_wedge_triaxial
    COMMAND triaxial run ${CMAKE_CURRENT_SOURCE_DIR}/wedge_triaxial/wedge_triaxial.prm
            --output ${CMAKE_CURRENT_BINARY_DIR}/wedge_triaxial_out --overwrite
            --set "Loading/Final axial strain=0.005" --set "Numerics/Threads=1")
  set_tests_properties(example_wedge_triaxial PROPERTIES LABELS "regression;app" TIMEOUT 300)
endif()
