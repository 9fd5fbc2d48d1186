target_sources(versor_renderer PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/image_metrics.cpp ${CMAKE_CURRENT_LIST_DIR}/image_metrics.h
)
