# The layering of renderer/ (cmake/versor_modules.cmake), held to every #include: the shared
# include directories would let an upward or sideways include build, this test does not.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
    message(WARNING "python3 not found: the layering tests are skipped")
    return()
endif()
include(${PROJECT_SOURCE_DIR}/cmake/versor_modules.cmake)
set(graph)
foreach(module IN LISTS VERSOR_MODULES)
    string(JOIN "," used ${VERSOR_MODULE_USES_${module}})
    list(APPEND graph "${module}=${used}")
endforeach()
add_test(NAME layering.includes
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/check_layering.py ${PROJECT_SOURCE_DIR}/renderer ${graph})
# The checker itself, on made-up trees with bad includes.
add_test(NAME layering.checker COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering_test.py)
set_tests_properties(layering.includes layering.checker PROPERTIES LABELS layering TIMEOUT 60)
