# Benchmarks print their figures; they are run by hand (figures in the README) and a short
# version of each runs in CTest as a smoke test (label "bench").
add_executable(dem_throughput dem_throughput.cpp)
target_link_libraries(dem_throughput PRIVATE wedge_packing)
target_include_directories(dem_throughput PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(WEDGE_BUILD_TESTS)
  # Smoke run: the program must settle a packing, step it and print its JSON figures.
  add_test(NAME bench_dem_throughput_smoke COMMAND dem_throughput --particles 600 --steps 200 --settle-steps 2000)
  set_tests_properties(bench_dem_throughput_smoke PROPERTIES LABELS "regression;dem"
    PASS_REGULAR_EXPRESSION "\"particle_steps_per_second\": [1-9][0-9]*")
endif()

# The periodic wedge's saving: full cylinder against wedges of 90, 45 and 30 degrees.
add_executable(wedge_cost wedge_cost.cpp)
target_link_libraries(wedge_cost PRIVATE wedge_triaxial wedge_packing)
if(WEDGE_BUILD_TESTS)
  add_test(NAME bench_wedge_cost_smoke COMMAND wedge_cost --wedge-particles 300 --steps 50)
  set_tests_properties(bench_wedge_cost_smoke PROPERTIES LABELS "regression;dem"
    PASS_REGULAR_EXPRESSION "\"image_overhead\": ")
endif()

# The deal.II membrane: assembly, solve and explicit-step costs at 1k, 10k, 50k DOFs.
add_executable(membrane_benchmark membrane_benchmark.cpp)
target_link_libraries(membrane_benchmark PRIVATE wedge_fem)

# The densest porosity the packing generator reaches, seed by seed, for the scenes the examples
# and tests generate, against what they ask for (figures in docs/performance.md).
add_executable(packing_density packing_density.cpp)
target_link_libraries(packing_density PRIVATE wedge_packing)
if(WEDGE_BUILD_TESTS)
  add_test(NAME bench_packing_density_smoke COMMAND packing_density --scene small_wedge --seeds 2)
  set_tests_properties(bench_packing_density_smoke PROPERTIES LABELS "regression;dem"
    PASS_REGULAR_EXPRESSION "\"worst_densest\": 0\\.[0-9]+")
endif()
