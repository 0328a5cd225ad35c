add_executable(platen_compression platen_compression/platen_compression.cpp)
target_link_libraries(platen_compression PRIVATE wedge_triaxial wedge_packing)
if(WEDGE_BUILD_TESTS)
  # The box example (a DEM-only triaxial test in a box with servo side walls) runs in CI with
  # 600 particles so that it cannot rot.
  add_test(NAME example_platen_compression COMMAND platen_compression --particles 600)
  set_tests_properties(example_platen_compression PROPERTIES LABELS "regression;dem")
endif()
if(WEDGE_BUILD_TESTS)
  # The small wedge example (wedge_triaxial.prm: under the membrane) through the command line,
  # shortened to 0.5% axial strain on one thread; the program fails (non-zero exit) if
  # consolidation does not reach sigma_3.  Each run replaces the previous one's results
  # (--overwrite).
  add_test(NAME example_wedge_triaxial
    COMMAND triaxial run ${CMAKE_CURRENT_SOURCE_DIR}/wedge_triaxial/wedge_triaxial.prm
            --output ${CMAKE_CURRENT_BINARY_DIR}/wedge_triaxial_out --overwrite
            --set "Loading/Final axial strain=0.005" --set "Numerics/Threads=1")
  set_tests_properties(example_wedge_triaxial PROPERTIES LABELS "regression;app" TIMEOUT 300
                       FIXTURES_SETUP wedge_triaxial_out)
  # Its figures: the shear starts smoothly from the consolidated state (the first row's ratio).
  add_test(NAME example_wedge_triaxial_figures
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py ${CMAKE_CURRENT_BINARY_DIR}/wedge_triaxial_out
            --start-within 0.02)
  set_tests_properties(example_wedge_triaxial_figures PROPERTIES LABELS "regression;app"
                       FIXTURES_REQUIRED wedge_triaxial_out)
endif()
if(WEDGE_BUILD_TESTS)
  # The examples on the physical specimen, each shortened (a quarter of the height, target
  # porosity 0.41, one thread) and run to a fraction of its program; then check_example.py
  # (standard-library Python) checks its figures: the first shear row, the turns where the
  # program lists them, the unloads at q = 0, the poly-disperse fractions, the holds at their
  # pressures.
  set(short --set "Geometry/Height=0.05" --set "Preparation/Target porosity=0.41" --set "Numerics/Threads=1")
  set(check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py)
  function(wedge_example name prm check_args)
    add_test(NAME example_${name}
      COMMAND triaxial run ${CMAKE_CURRENT_SOURCE_DIR}/${prm} --output ${CMAKE_CURRENT_BINARY_DIR}/${name}_out
              --overwrite ${short} ${ARGN})
    add_test(NAME example_${name}_figures COMMAND ${check} ${CMAKE_CURRENT_BINARY_DIR}/${name}_out ${check_args})
    set_tests_properties(example_${name} PROPERTIES LABELS "regression;app" TIMEOUT 300 FIXTURES_SETUP ${name}_out)
    set_tests_properties(example_${name}_figures PROPERTIES LABELS "regression;app" FIXTURES_REQUIRED ${name}_out)
  endfunction()
  # The default example (scripts/setup.sh example: the membrane test of the physical specimen)
  # through the same file, so that it cannot rot: a quarter of the height (H = 50 mm, ~920
  # spheres, which densify to 0.404 at most there: target 0.41), 0.3% axial strain, one thread.
  wedge_example(physical_specimen wedge_triaxial/physical_specimen.prm "--start-within=0.02"
    --set "Loading/Final axial strain=0.003")
  wedge_example(reversals reversals/reversals.prm
    "--turns=6;--strain-turns=0.001,-,0.002,-,0.003,-;--unload-deviator-max=1600;--fractions=0.004:0.3333,0.005:0.3333,0.006:0.3333"
    --set "Loading/Reversals/Points=0.001, 0.002, 0.003" --set "Loading/Final axial strain=0.004")
  wedge_example(cyclic cyclic/cyclic.prm "--turns=6;--strain-turns=0.0025,0.0015,0.0025,0.0015,0.0025,0.0015"
    --set "Loading/Cyclic/Mean=0.002" --set "Loading/Cyclic/Amplitude=0.0005" --set "Loading/Cyclic/Cycles=3"
    --set "Loading/Ramp strain=0.0005")
  wedge_example(isotropic isotropic/isotropic.prm "--pressures=160e3,80e3,160e3"
    --set "Loading/Isotropic/Pressures=160e3, 80e3, 160e3")
  # membrane_vs_rigid: the same specimen under both boundaries to 0.3%, then side_by_side.py
  # (the table, the plot where matplotlib is installed) checks that both shears start at
  # sigma_1 / sigma_3 within 2% of 1.
  foreach(boundary membrane "rigid cylinder")
    string(REPLACE " " "_" tag "${boundary}")
    add_test(NAME example_membrane_vs_rigid_${tag}
      COMMAND triaxial run ${CMAKE_CURRENT_SOURCE_DIR}/membrane_vs_rigid/membrane_vs_rigid.prm
              --output ${CMAKE_CURRENT_BINARY_DIR}/vs_${tag}_out --overwrite ${short}
              --set "Loading/Final axial strain=0.003" --set "Lateral boundary/Type=${boundary}")
    set_tests_properties(example_membrane_vs_rigid_${tag} PROPERTIES LABELS "regression;app" TIMEOUT 300
                         FIXTURES_SETUP vs_${tag}_out)
  endforeach()
  add_test(NAME example_membrane_vs_rigid_figures
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/membrane_vs_rigid/side_by_side.py
            ${CMAKE_CURRENT_BINARY_DIR}/vs_membrane_out ${CMAKE_CURRENT_BINARY_DIR}/vs_rigid_cylinder_out
            --png ${CMAKE_CURRENT_BINARY_DIR}/membrane_vs_rigid.png --start-within 0.02)
  set_tests_properties(example_membrane_vs_rigid_figures PROPERTIES LABELS "regression;app"
                       FIXTURES_REQUIRED "vs_membrane_out;vs_rigid_cylinder_out")
endif()
