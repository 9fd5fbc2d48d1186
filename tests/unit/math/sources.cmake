target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/rotation_test_support.h
    ${CMAKE_CURRENT_LIST_DIR}/quaternion_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/rotation_matrix_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/euler_angles_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/quaternion_interpolation_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/imath_oracle_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/trs_transform_test.cpp
)
# Imath's Quat is the independent oracle the rotation library is checked against.
target_link_libraries(unit_tests PRIVATE Imath::Imath)
