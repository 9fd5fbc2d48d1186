# The eight-lane objects (compiled with -mavx2) define only eight-lane code: no function a
# one-lane caller could link to (check_symbols.py says why). Nothing to check without them.
if(NOT VERSOR_EIGHT_LANE_OPTIONS)
    return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME eight_lanes.objects_define_only_eight_lane_code
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.py ${CMAKE_NM}
                 $<TARGET_OBJECTS:versor_integrator> $<TARGET_OBJECTS:unit_tests>
         COMMAND_EXPAND_LISTS)
set_tests_properties(eight_lanes.objects_define_only_eight_lane_code PROPERTIES LABELS eight_lanes TIMEOUT 60)
