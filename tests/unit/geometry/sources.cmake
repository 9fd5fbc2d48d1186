target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/triangle_mesh_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/shapes_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/instanced_scene_test.cpp
)
