target_sources(versor_renderer PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/vec3.h
    ${CMAKE_CURRENT_LIST_DIR}/mat3.h
    ${CMAKE_CURRENT_LIST_DIR}/mat4.h
    ${CMAKE_CURRENT_LIST_DIR}/vec2.h
    ${CMAKE_CURRENT_LIST_DIR}/rgb.h
    ${CMAKE_CURRENT_LIST_DIR}/frame.h
)
