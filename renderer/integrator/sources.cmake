target_sources(versor_renderer PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/camera.cpp ${CMAKE_CURRENT_LIST_DIR}/camera.h
)
