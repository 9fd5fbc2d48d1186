target_sources(versor_math PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/vec3.h
    ${CMAKE_CURRENT_LIST_DIR}/mat3.h
    ${CMAKE_CURRENT_LIST_DIR}/mat4.h
    ${CMAKE_CURRENT_LIST_DIR}/vec2.h
    ${CMAKE_CURRENT_LIST_DIR}/rgb.h
    ${CMAKE_CURRENT_LIST_DIR}/frame.h
    ${CMAKE_CURRENT_LIST_DIR}/lanes.h
    ${CMAKE_CURRENT_LIST_DIR}/lanes8.h
    ${CMAKE_CURRENT_LIST_DIR}/lane_support.h
    ${CMAKE_CURRENT_LIST_DIR}/degrees.h
    ${CMAKE_CURRENT_LIST_DIR}/quaternion.cpp ${CMAKE_CURRENT_LIST_DIR}/quaternion.h
    ${CMAKE_CURRENT_LIST_DIR}/rotation_matrix.cpp ${CMAKE_CURRENT_LIST_DIR}/rotation_matrix.h
    ${CMAKE_CURRENT_LIST_DIR}/euler_angles.cpp ${CMAKE_CURRENT_LIST_DIR}/euler_angles.h
    ${CMAKE_CURRENT_LIST_DIR}/quaternion_interpolation.cpp ${CMAKE_CURRENT_LIST_DIR}/quaternion_interpolation.h
)
