# The project's image regression suite: every case of cases.txt renders its scene at a low
# sample count and is checked against its high-sample reference with `versor compare
# --statistical` (run_case.sh). Failing cases leave their images in
# <build>/regression-failures/<name>/. Regenerate references with update_references.sh.
find_program(VERSOR_REGRESSION_BASH bash)
if(NOT VERSOR_REGRESSION_BASH)
    message(WARNING "bash not found: the regression tests are skipped")
    return()
endif()

file(STRINGS cases.txt regression_lines REGEX "^[a-z]")
foreach(line IN LISTS regression_lines)
    string(REGEX MATCH "^[a-z_0-9]+" name "${line}")
    add_test(NAME regression.${name}
             COMMAND ${VERSOR_REGRESSION_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:versor> ${name}
                     ${PROJECT_BINARY_DIR}/regression-failures)
    set_tests_properties(regression.${name} PROPERTIES LABELS regression TIMEOUT 120)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cases.txt)
