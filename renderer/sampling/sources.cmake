target_sources(versor_sampling PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/warp.h
    ${CMAKE_CURRENT_LIST_DIR}/hash.h
    ${CMAKE_CURRENT_LIST_DIR}/sobol.h
    ${CMAKE_CURRENT_LIST_DIR}/pixel_sampler.h
)
