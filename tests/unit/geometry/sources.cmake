target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/triangle_mesh_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/shapes_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/device_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/instanced_scene_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/hit_filter_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/prototype_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/ray_offset_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/build_determinism_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/obj_loader_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/polygon_triangulation_test.cpp
)
# The determinism test builds BVHs under TBB arenas of different sizes.
target_link_libraries(unit_tests PRIVATE TBB::tbb)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/motion_instance_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/tangent_generation_test.cpp)
