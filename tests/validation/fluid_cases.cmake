# Fluid path of the blocksph command line: xml_cases/StillWater2D through gencase and blocksph
# for a short time (--tmax 0.05), checking the exit code, the VTK series at every TimeOut, the
# log summary (no particle excluded) and the Run.csv columns. The physics of the same case
# (hydrostatic pressure, rest) is checked to TimeMax by tests/unit/solver/test_fluid_stillwater.
# The same file is the check script (cmake -P).
if(CMAKE_SCRIPT_MODE_FILE)
    function(run_expect expected)
        execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                        ERROR_VARIABLE err)
        if(NOT "${rc}" STREQUAL "${expected}")
            message(FATAL_ERROR "${ARGN}\n-> exit ${rc}, expected ${expected}\n${out}\n${err}")
        endif()
        set(last_output "${out}${err}" PARENT_SCOPE)
    endfunction()
    function(require_file path)
        if(NOT EXISTS "${path}")
            message(FATAL_ERROR "missing output file ${path}")
        endif()
    endfunction()

    file(REMOVE_RECURSE ${WORK})
    run_expect(0 ${GENCASE} ${CASE} ${WORK}/case/${NAME} --no-vtk)
    # TimeOut 0.1 s is overridden to 0.01 s: parts 0000 (t = 0) to 0005 (t = 0.05).
    run_expect(0 ${BLOCKSPH} ${WORK}/case/${NAME} ${WORK}/out --tmax 0.05 --tout 0.01 --threads 1)
    foreach(part 0000 0005)
        require_file(${WORK}/out/particles/PartFluid_${part}.vtp)
    endforeach()
    if(EXISTS ${WORK}/out/particles/PartFluid_0006.vtp)
        message(FATAL_ERROR "more VTK parts than output times")
    endif()
    require_file(${WORK}/out/particles/PartFluid.pvd)
    require_file(${WORK}/out/particles/PartBound.vtp)
    file(READ ${WORK}/out/Run.out log)
    if(NOT log MATCHES "excluded fluid particles: 0 ")
        message(FATAL_ERROR "Run.out does not report zero excluded particles:\n${log}")
    endif()
    if(NOT log MATCHES "StepAlgorithm +\\= symplectic +\\(XML\\)")
        message(FATAL_ERROR "Run.out does not log StepAlgorithm with its source:\n${log}")
    endif()
    file(STRINGS ${WORK}/out/Run.csv summary)
    list(GET summary 0 header)
    set(expected_header "case,step_algorithm,particles,fluid_start,fluid_end,steps,physical_time_s,wall_time_s,steps_per_s,ns_per_particle_step,peak_memory_mib,dts_adjusted_to_dtmin,excluded_position,excluded_density_low,excluded_density_high,exit_status")
    if(NOT header STREQUAL expected_header)
        message(FATAL_ERROR "Run.csv header:\n${header}\nexpected\n${expected_header}")
    endif()
    list(GET summary 1 line)
    # 1600 particles, 1225 fluid at the start and at the end, physical time 0.05 s, success.
    if(NOT line MATCHES "^${NAME},symplectic,1600,1225,1225,[0-9]+,0\\.05,.*,0,0,0,success$")
        message(FATAL_ERROR "Run.csv: ${line}")
    endif()
    return()
endif()

add_test(NAME blocksph.fluid.StillWater2D
         COMMAND ${CMAKE_COMMAND} -DBLOCKSPH=$<TARGET_FILE:blocksph>
                 -DGENCASE=$<TARGET_FILE:gencase>
                 -DCASE=${PROJECT_SOURCE_DIR}/xml_cases/StillWater2D/StillWater2D_Def.xml
                 -DNAME=StillWater2D -DWORK=${PROJECT_BINARY_DIR}/test_work/blocksph/StillWater2D
                 -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(blocksph.fluid.StillWater2D PROPERTIES TIMEOUT 120)
