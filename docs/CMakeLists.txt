# docs/parameters.md is generated from `triaxial print-parameters` by scripts/parameters_doc.py;
# this test fails when the committed file no longer matches the program (regenerate it with
# `/usr/bin/python3 scripts/parameters_doc.py build/app/triaxial`).  /usr/bin/python3: the script
# needs the standard library only.
if(WEDGE_BUILD_TESTS)
  add_test(NAME docs_parameters_current
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/parameters_doc.py --check $<TARGET_FILE:triaxial>)
  set_tests_properties(docs_parameters_current PROPERTIES LABELS "unit;app" TIMEOUT 60)
endif()
