target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/distribution_1d_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/distribution_2d_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/alias_table_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/area_light_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/point_light_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/spot_light_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/shape_light_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sun_light_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/environment_light_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/light_sampler_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/light_selection_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/area_bounds_lanes_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/spherical_triangle_test.cpp
)
