target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/camera_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bsdf_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diffuse_bsdf_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/material_hit_filter_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/rough_conductor_bsdf_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/smooth_dielectric_bsdf_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ggx_distribution_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ggx_albedo_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/dielectric_albedo_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/principled_bsdf_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/principled_transmission_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/principled_clearcoat_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/transmission_light_sampling_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ray_cone_test.cpp
)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/camera_motion_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/path_tracer_area_light_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/wide_diffuse_shading_test.cpp)
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/lane_pieces.h
    ${CMAKE_CURRENT_LIST_DIR}/lane_pieces_eight.cpp
    ${CMAKE_CURRENT_LIST_DIR}/lane_pieces_test.cpp
)
# The eight-lane pieces are AVX2 code as a whole, as the kernel is (renderer/math/lanes.h).
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/lane_pieces_eight.cpp PROPERTIES
    COMPILE_OPTIONS "${VERSOR_EIGHT_LANE_OPTIONS}")
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/normal_mapping_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/camera_projection_test.cpp)
