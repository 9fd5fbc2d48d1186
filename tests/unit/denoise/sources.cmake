target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/negative_exp_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/patch_distance_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/nfor_denoiser_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/denoise_channels_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/temporal_filter_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sequence_denoiser_test.cpp
)
