target_sources(versor_render PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/tile_scheduler.cpp ${CMAKE_CURRENT_LIST_DIR}/tile_scheduler.h
    ${CMAKE_CURRENT_LIST_DIR}/render_world.cpp ${CMAKE_CURRENT_LIST_DIR}/render_world.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_renderer.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_renderer.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_output.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_output.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_renderer.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_renderer.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_poses.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_poses.h
    ${CMAKE_CURRENT_LIST_DIR}/render_key.cpp ${CMAKE_CURRENT_LIST_DIR}/render_key.h
    ${CMAKE_CURRENT_LIST_DIR}/sequence_renderer.cpp ${CMAKE_CURRENT_LIST_DIR}/sequence_renderer.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_memory.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_memory.h
    ${CMAKE_CURRENT_LIST_DIR}/sampling_rounds.cpp ${CMAKE_CURRENT_LIST_DIR}/sampling_rounds.h
    ${CMAKE_CURRENT_LIST_DIR}/motion_vectors.cpp ${CMAKE_CURRENT_LIST_DIR}/motion_vectors.h
)
target_link_libraries(versor_render PUBLIC TBB::tbb)
