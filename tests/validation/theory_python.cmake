# Theory references of the DEM validation cases (tools/theory/) and the comparison tools
# (tools/compare_dem.py, tools/speed_error.py): Python unit tests on analytic limits and on
# synthetic runs, so they need neither the solver nor ../shared. /usr/bin/python3 on purpose:
# Debian's numpy and matplotlib live there.
file(GLOB theory_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/theory/test_*.py)
foreach(t ${theory_tests})
    get_filename_component(name ${t} NAME_WE)
    string(REPLACE "test_" "" name ${name})
    add_test(NAME theory.${name}
             COMMAND /usr/bin/python3 -m unittest -v test_${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/theory)
    # Matplotlib writes its cache under HOME; keep it inside the build tree.
    set_tests_properties(theory.${name} PROPERTIES TIMEOUT 120 LABELS theory
                         ENVIRONMENT "MPLCONFIGDIR=${PROJECT_BINARY_DIR}/mplconfig;PYTHONDONTWRITEBYTECODE=1")
endforeach()
