target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/expect_error.h
    ${CMAKE_CURRENT_LIST_DIR}/error_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/number_list_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/output_target_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/input_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/json_output_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/duration_text_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/denormals_flushed_to_zero_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/plural_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/process_runner_test.cpp
)
