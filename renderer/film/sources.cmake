target_sources(versor_renderer PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/film.cpp ${CMAKE_CURRENT_LIST_DIR}/film.h
)
