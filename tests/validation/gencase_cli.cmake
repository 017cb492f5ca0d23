# Command-line contract of gencase: help, the project's cases, the DualSPHysics examples, and the
# bad-input corpus (exit code 2, file:line:element message, no output).
set(GENCASE_BIN $<TARGET_FILE:gencase>)
set(VALIDATION_DIR ${CMAKE_CURRENT_SOURCE_DIR}/validation)

add_test(NAME gencase.help COMMAND gencase --help)
set_tests_properties(gencase.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: gencase")

add_test(NAME gencase.no_arguments COMMAND gencase)
set_tests_properties(gencase.no_arguments PROPERTIES WILL_FAIL TRUE)

file(GLOB bad_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_cases/*.xml)
foreach(f ${bad_cases})
    get_filename_component(name ${f} NAME_WE)
    add_test(NAME gencase.bad_input.${name}
             COMMAND ${VALIDATION_DIR}/check_bad_input.sh ${GENCASE_BIN} ${f}
                     ${PROJECT_BINARY_DIR}/test_work/bad_input/${name})
endforeach()

# Every project case generates.
file(GLOB project_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/xml_cases/*/*_Def.xml)
foreach(f ${project_cases})
    get_filename_component(name ${f} NAME_WE)
    add_test(NAME gencase.case.${name}
             COMMAND ${VALIDATION_DIR}/check_gencase_case.sh ${GENCASE_BIN} ${f}
                     ${PROJECT_BINARY_DIR}/test_work/cases/${name})
endforeach()

# DualSPHysics's own examples go through unmodified (skipped where ../shared is absent).
foreach(name CaseDambreakVal2D_Def CaseDambreak_Def)
    add_test(NAME gencase.dualsphysics.${name}
             COMMAND ${VALIDATION_DIR}/check_gencase_case.sh ${GENCASE_BIN}
                     ${PROJECT_SOURCE_DIR}/../shared/data/dualsphysics-examples/${name}.xml
                     ${PROJECT_BINARY_DIR}/test_work/dualsphysics/${name})
    set_tests_properties(gencase.dualsphysics.${name} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
