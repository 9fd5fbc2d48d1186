target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/atomic_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/display_image_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/display_transform_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/exr_file_check_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/exr_header_scan_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/exr_writer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_reader_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mip_pyramid_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/oiio_plugin_loader_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/png_encoder_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/png_writer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_map_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_test.cpp
)
# The image tests write and inspect files with OpenImageIO directly; the renderer itself only
# loads it as a module (renderer/image/oiio_plugin_api.h).
target_link_libraries(unit_tests PRIVATE OpenImageIO::OpenImageIO)
