# Loads the VTK files BlockSPH writes with the real VTK library (python3-vtk9, installed by
# tools/install_deps.sh): the C++ parse-back in tests/unit/io checks our reading of the format,
# this checks VTK's. Two tests: the first writes the samples (fixture), the second checks them.
add_executable(vtk_sample_writer ${CMAKE_CURRENT_LIST_DIR}/vtk_sample_writer.cpp)
target_link_libraries(vtk_sample_writer PRIVATE blocksph_io blocksph_warnings)

set(BLOCKSPH_VTK_SAMPLE_DIR ${PROJECT_BINARY_DIR}/vtk_samples)
add_test(NAME io_vtk_write_samples COMMAND vtk_sample_writer ${BLOCKSPH_VTK_SAMPLE_DIR})
set_tests_properties(io_vtk_write_samples PROPERTIES FIXTURES_SETUP io_vtk_samples)
# /usr/bin/python3 on purpose: the distribution's python3-vtk9 lives there, not in a virtualenv.
add_test(NAME io_vtk_python_check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_vtk.py ${BLOCKSPH_VTK_SAMPLE_DIR})
set_tests_properties(io_vtk_python_check PROPERTIES FIXTURES_REQUIRED io_vtk_samples TIMEOUT 120)
