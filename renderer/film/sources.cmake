target_sources(versor_film PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/film.cpp ${CMAKE_CURRENT_LIST_DIR}/film.h
)
