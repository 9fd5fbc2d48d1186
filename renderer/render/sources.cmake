target_sources(versor_renderer PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/tile_scheduler.cpp ${CMAKE_CURRENT_LIST_DIR}/tile_scheduler.h
)
target_link_libraries(versor_renderer PUBLIC TBB::tbb)
