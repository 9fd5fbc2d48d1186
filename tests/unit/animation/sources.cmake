# Tests of renderer/animation.
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/animation_test_support.h
    ${CMAKE_CURRENT_LIST_DIR}/vector_track_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/rotation_track_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/spin_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/animated_transform_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/great_arc_test.cpp
)
# Imath's slerp and matrices are the independent oracle the tracks are checked against.
target_link_libraries(unit_tests PRIVATE Imath::Imath)
