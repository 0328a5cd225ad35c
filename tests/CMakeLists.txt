# GoogleTest suites, run through CTest.  Each executable carries two labels: its tier
# (unit, validation, regression) and its module (dem, fem, coupling, app):
#   ctest -L unit      ctest -L validation      ctest -L dem
function(wedge_add_test name source tier module)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wedge_dem GTest::gtest_main)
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
wedge_add_test(test_dem_rolling dem/test_rolling.cpp validation dem)
wedge_add_test(test_dem_energy dem/test_energy.cpp validation dem)
wedge_add_test(test_dem_servo_wall dem/test_servo_wall.cpp validation dem)
wedge_add_test(test_dem_determinism dem/test_determinism.cpp regression dem)

wedge_add_test(test_dem_packing dem/test_packing.cpp unit dem)
