target_sources(versor_denoise PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/denoise_channels.cpp ${CMAKE_CURRENT_LIST_DIR}/denoise_channels.h
    ${CMAKE_CURRENT_LIST_DIR}/denoise_input.h
    ${CMAKE_CURRENT_LIST_DIR}/denoise_settings.h
    ${CMAKE_CURRENT_LIST_DIR}/denoised_file.cpp ${CMAKE_CURRENT_LIST_DIR}/denoised_file.h
    ${CMAKE_CURRENT_LIST_DIR}/negative_exp.h
    ${CMAKE_CURRENT_LIST_DIR}/nfor_denoiser.cpp ${CMAKE_CURRENT_LIST_DIR}/nfor_denoiser.h
    ${CMAKE_CURRENT_LIST_DIR}/padded_planes.cpp ${CMAKE_CURRENT_LIST_DIR}/padded_planes.h
    ${CMAKE_CURRENT_LIST_DIR}/patch_distance.cpp ${CMAKE_CURRENT_LIST_DIR}/patch_distance.h
    ${CMAKE_CURRENT_LIST_DIR}/pixel_distance.h
    ${CMAKE_CURRENT_LIST_DIR}/sequence_denoiser.cpp ${CMAKE_CURRENT_LIST_DIR}/sequence_denoiser.h
    ${CMAKE_CURRENT_LIST_DIR}/temporal_filter.cpp ${CMAKE_CURRENT_LIST_DIR}/temporal_filter.h
    ${CMAKE_CURRENT_LIST_DIR}/vector_clones.h
    ${CMAKE_CURRENT_LIST_DIR}/window_regression.cpp ${CMAKE_CURRENT_LIST_DIR}/window_regression.h
)
target_link_libraries(versor_denoise PUBLIC TBB::tbb)
# The denoiser's loops select between values instead of branching (patch_distance.cpp); GCC
# turns them into vector code only when it may assume that floating-point operations do not
# trap, which Versor never relies on. The results are the same bits either way.
target_compile_options(versor_denoise PRIVATE -fno-trapping-math)
