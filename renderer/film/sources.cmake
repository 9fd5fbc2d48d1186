target_sources(versor_film PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/film.cpp ${CMAKE_CURRENT_LIST_DIR}/film.h
    ${CMAKE_CURRENT_LIST_DIR}/adaptive_settings.h
    ${CMAKE_CURRENT_LIST_DIR}/convergence.cpp ${CMAKE_CURRENT_LIST_DIR}/convergence.h
    ${CMAKE_CURRENT_LIST_DIR}/screen_motion.h
)
