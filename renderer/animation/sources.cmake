target_sources(versor_animation PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/vector_track.cpp
    ${CMAKE_CURRENT_LIST_DIR}/vector_track.h
    ${CMAKE_CURRENT_LIST_DIR}/rotation_track.cpp
    ${CMAKE_CURRENT_LIST_DIR}/rotation_track.h
    ${CMAKE_CURRENT_LIST_DIR}/spin.cpp
    ${CMAKE_CURRENT_LIST_DIR}/spin.h
    ${CMAKE_CURRENT_LIST_DIR}/animated_transform.cpp
    ${CMAKE_CURRENT_LIST_DIR}/animated_transform.h
    ${CMAKE_CURRENT_LIST_DIR}/key_segment.h
    ${CMAKE_CURRENT_LIST_DIR}/great_arc.cpp
    ${CMAKE_CURRENT_LIST_DIR}/great_arc.h
)
