target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/tile_scheduler_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/analytic_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/principled_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/principled_maps_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/alpha_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/light_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/shape_light_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/shadow_catcher_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gltf_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/instancing_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/frame_output_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sequence_render_test.cpp
)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/motion_world_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/motion_blur_render_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/scale_invariance_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/frame_memory_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/sampling_rounds_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/adaptive_render_test.cpp)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/motion_vectors_test.cpp)
