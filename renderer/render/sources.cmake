target_sources(versor_renderer PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/tile_scheduler.cpp ${CMAKE_CURRENT_LIST_DIR}/tile_scheduler.h
    ${CMAKE_CURRENT_LIST_DIR}/render_world.cpp ${CMAKE_CURRENT_LIST_DIR}/render_world.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_renderer.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_renderer.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_output.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_output.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_renderer.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_renderer.h
    # TEMPORARY until the module owners finish: move into scene/ and integrator/ sources.cmake.
    ${CMAKE_CURRENT_LIST_DIR}/../scene/scene_loader.cpp
    ${CMAKE_CURRENT_LIST_DIR}/../scene/transform_reading.cpp
    ${CMAKE_CURRENT_LIST_DIR}/../scene/material_reading.cpp
    ${CMAKE_CURRENT_LIST_DIR}/../scene/object_reading.cpp
)
target_link_libraries(versor_renderer PUBLIC TBB::tbb)
