target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/tile_scheduler_test.cpp
)
