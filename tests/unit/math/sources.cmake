target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/rotation_test_support.h
    ${CMAKE_CURRENT_LIST_DIR}/quaternion_test.cpp
)
# Imath's Quat is the independent oracle the rotation library is checked against.
target_link_libraries(unit_tests PRIVATE Imath::Imath)
