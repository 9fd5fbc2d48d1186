# Tests of renderer/sequence.
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/frame_file_format_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/frame_list_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/frame_resume_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/output_pattern_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sequence_error_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/stale_temporaries_test.cpp
)
