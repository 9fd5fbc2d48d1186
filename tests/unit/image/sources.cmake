target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/atomic_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/exr_writer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_reader_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/png_writer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_test.cpp
)
