target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/film_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/convergence_test.cpp
)
target_sources(unit_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/film_motion_test.cpp)
