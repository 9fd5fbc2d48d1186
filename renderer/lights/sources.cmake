target_sources(versor_lights PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/piecewise_constant.h
    ${CMAKE_CURRENT_LIST_DIR}/distribution_1d.cpp ${CMAKE_CURRENT_LIST_DIR}/distribution_1d.h
    ${CMAKE_CURRENT_LIST_DIR}/distribution_2d.cpp ${CMAKE_CURRENT_LIST_DIR}/distribution_2d.h
    ${CMAKE_CURRENT_LIST_DIR}/alias_table.cpp ${CMAKE_CURRENT_LIST_DIR}/alias_table.h
    ${CMAKE_CURRENT_LIST_DIR}/light_sample.h
    ${CMAKE_CURRENT_LIST_DIR}/emissive_triangle.h
    ${CMAKE_CURRENT_LIST_DIR}/spherical_triangle.cpp ${CMAKE_CURRENT_LIST_DIR}/spherical_triangle.h
    ${CMAKE_CURRENT_LIST_DIR}/area_light.cpp ${CMAKE_CURRENT_LIST_DIR}/area_light.h
    ${CMAKE_CURRENT_LIST_DIR}/point_light.cpp ${CMAKE_CURRENT_LIST_DIR}/point_light.h
    ${CMAKE_CURRENT_LIST_DIR}/spot_light.cpp ${CMAKE_CURRENT_LIST_DIR}/spot_light.h
    ${CMAKE_CURRENT_LIST_DIR}/sphere_light.cpp ${CMAKE_CURRENT_LIST_DIR}/sphere_light.h
    ${CMAKE_CURRENT_LIST_DIR}/disk_light.cpp ${CMAKE_CURRENT_LIST_DIR}/disk_light.h
    ${CMAKE_CURRENT_LIST_DIR}/directional_light.cpp ${CMAKE_CURRENT_LIST_DIR}/directional_light.h
    ${CMAKE_CURRENT_LIST_DIR}/environment_map.cpp ${CMAKE_CURRENT_LIST_DIR}/environment_map.h
    ${CMAKE_CURRENT_LIST_DIR}/environment_light.cpp ${CMAKE_CURRENT_LIST_DIR}/environment_light.h
    ${CMAKE_CURRENT_LIST_DIR}/light_bounds.cpp ${CMAKE_CURRENT_LIST_DIR}/light_bounds.h
    ${CMAKE_CURRENT_LIST_DIR}/area_bounds_lanes.cpp ${CMAKE_CURRENT_LIST_DIR}/area_bounds_lanes.h
    ${CMAKE_CURRENT_LIST_DIR}/light_sampler.cpp ${CMAKE_CURRENT_LIST_DIR}/light_sampler.h
)
