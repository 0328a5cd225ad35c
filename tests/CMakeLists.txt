# GoogleTest suites, run through CTest.  Each executable carries two labels: its tier
# (unit, validation, regression) and its module (dem, fem, coupling, app):
#   ctest -L unit      ctest -L validation      ctest -L dem
function(wedge_add_test name source tier module)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wedge_dem wedge_packing wedge_io GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # gtest_add_tests scans the source for TEST() at configure time and returns the test names,
  # so that both labels can be set as a list (gtest_discover_tests splits a label list in
  # CMake 3.25 and the second label becomes a property name).
  gtest_add_tests(TARGET ${name} SOURCES ${source} TEST_LIST tests)
  set_tests_properties(${tests} PROPERTIES LABELS "${tier};${module}" TIMEOUT 600)
endfunction()

wedge_add_test(test_dem_contact_law dem/test_contact_law.cpp unit dem)
wedge_add_test(test_dem_input_errors dem/test_input_errors.cpp unit dem)
wedge_add_test(test_dem_neighbour_list dem/test_neighbour_list.cpp unit dem)
wedge_add_test(test_dem_hertz_impact dem/test_hertz_impact.cpp validation dem)
wedge_add_test(test_dem_time_step dem/test_time_step.cpp validation dem)
wedge_add_test(test_dem_rolling dem/test_rolling.cpp validation dem)
wedge_add_test(test_dem_energy dem/test_energy.cpp validation dem)
wedge_add_test(test_dem_servo_wall dem/test_servo_wall.cpp validation dem)
wedge_add_test(test_dem_determinism dem/test_determinism.cpp regression dem)

wedge_add_test(test_dem_packing dem/test_packing.cpp unit dem)
wedge_add_test(test_dem_wedge dem/test_wedge.cpp validation dem)
wedge_add_test(test_dem_external_boundary dem/test_external_boundary.cpp validation dem)
target_link_libraries(test_dem_external_boundary PRIVATE OpenMP::OpenMP_CXX) # a body's search in the pair phase
wedge_add_test(test_dem_wedge_packing dem/test_wedge_packing.cpp unit dem)
wedge_add_test(test_dem_stress_average dem/test_stress_average.cpp validation dem)
wedge_add_test(test_dem_thornton_fcc dem/test_thornton_fcc.cpp validation dem)

# fem: the deal.II membrane.  Few, grouped executables: each deal.II translation unit costs
# ~20 s to compile.  One CTest test per executable (each runs in about a second): a list of
# labels set through gtest_discover_tests(PROPERTIES LABELS "a;b") is split on the way, and the
# second label then becomes a property name (the generated file reads "LABELS unit fem").
function(wedge_add_fem_test name source tier)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wedge_fem GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${tier};fem" TIMEOUT 300)
endfunction()

wedge_add_fem_test(test_fem_membrane fem/test_membrane_unit.cpp unit)
wedge_add_fem_test(test_fem_surface_queries fem/test_surface_queries.cpp unit)
wedge_add_fem_test(test_fem_sparse_lu fem/test_sparse_lu.cpp unit)
wedge_add_fem_test(test_fem_validation fem/test_membrane_validation.cpp validation)

# coupling: the membrane as the DEM's lateral boundary (deal.II through fem/).
function(wedge_add_coupling_test name source tier)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wedge_membrane_coupling GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_add_tests(TARGET ${name} SOURCES ${source} TEST_LIST tests)
  set_tests_properties(${tests} PROPERTIES LABELS "${tier};coupling" TIMEOUT 600)
endfunction()

wedge_add_coupling_test(test_coupling_membrane_contacts coupling/test_membrane_contacts.cpp unit)
# The wedge under its membrane against the full specimen in the closed sleeve (a packing too).
wedge_add_coupling_test(test_coupling_membrane_replication coupling/test_membrane_replication.cpp validation)
target_link_libraries(test_coupling_membrane_replication PRIVATE wedge_packing)
wedge_add_coupling_test(test_coupling_thornton_membrane coupling/test_thornton_membrane.cpp validation)
target_link_libraries(test_coupling_thornton_membrane PRIVATE wedge_packing) # the FCC lattice

# dem: packing files.
wedge_add_test(test_dem_packing_csv dem/test_packing_csv.cpp unit dem)
# triaxial: the profiles' partition of the spheres among their bins.
wedge_add_test(test_dem_profiles dem/test_profiles.cpp unit dem)
target_link_libraries(test_dem_profiles PRIVATE wedge_triaxial)

# app: the `triaxial` program.  HDF5 packing files (unit) and the program end to end (its
# short wedge run is a regression test; the parameter checks run the program as a user does).
function(wedge_add_app_test name source tier)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wedge_app GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE TRIAXIAL_EXE="$<TARGET_FILE:triaxial>")
  add_dependencies(${name} triaxial)
  gtest_add_tests(TARGET ${name} SOURCES ${source} TEST_LIST tests)
  # A test that finds its tool missing (GTEST_SKIP) is reported skipped, not passed.
  set_tests_properties(${tests} PROPERTIES LABELS "${tier};app" TIMEOUT 600
                                           SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

wedge_add_app_test(test_app_packing_hdf5 app/test_packing_hdf5.cpp unit)
wedge_add_app_test(test_app_triaxial_cli app/test_triaxial_cli.cpp regression)
# The inputs and outputs of `triaxial run`: short runs of the program.
wedge_add_app_test(test_app_triaxial_inputs app/test_triaxial_inputs.cpp regression)
wedge_add_app_test(test_app_loading_programs app/test_loading_programs.cpp regression)
# results.h5 (h5py), results.xdmf (pvpython), summary.json, parameters.prm: a test whose tool
# is missing reports itself skipped.
wedge_add_app_test(test_app_results_output app/test_results_output.cpp regression)
