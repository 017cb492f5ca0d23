# Times the cell-list build + one force evaluation on the 2D dam-break particle set.
add_executable(bench_sph_forces bench_sph_forces.cpp)
target_link_libraries(bench_sph_forces PRIVATE blocksph_sph blocksph_warnings)
set_target_properties(bench_sph_forces PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
