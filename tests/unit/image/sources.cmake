target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/atomic_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/exr_writer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_test.cpp
)
