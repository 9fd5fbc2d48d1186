target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/warp_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sobol_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pixel_sampler_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/chi_square.cpp ${CMAKE_CURRENT_LIST_DIR}/chi_square.h
    ${CMAKE_CURRENT_LIST_DIR}/chi_square_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bsdf_chi_square_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/light_chi_square_test.cpp
)
