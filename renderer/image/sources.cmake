target_sources(versor_renderer PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp ${CMAKE_CURRENT_LIST_DIR}/atomic_file.h
    ${CMAKE_CURRENT_LIST_DIR}/exr_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/exr_writer.h
    ${CMAKE_CURRENT_LIST_DIR}/image.cpp ${CMAKE_CURRENT_LIST_DIR}/image.h
    ${CMAKE_CURRENT_LIST_DIR}/image_reader.cpp ${CMAKE_CURRENT_LIST_DIR}/image_reader.h
    ${CMAKE_CURRENT_LIST_DIR}/png_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/png_writer.h
    ${CMAKE_CURRENT_LIST_DIR}/srgb.h
    ${CMAKE_CURRENT_LIST_DIR}/texture.cpp ${CMAKE_CURRENT_LIST_DIR}/texture.h
    ${CMAKE_CURRENT_LIST_DIR}/tone_map.cpp ${CMAKE_CURRENT_LIST_DIR}/tone_map.h
)

# Debian 12's OpenImageIO export lists /usr/include/opencv4 as an include directory although
# OIIO's headers never include OpenCV, and CMake refuses a target whose include directory does
# not exist. Keep only the directories that exist, so the build does not need libopencv-dev.
foreach(_property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(_dirs OpenImageIO::OpenImageIO ${_property})
    if(_dirs)
        set(_existing)
        foreach(_dir IN LISTS _dirs)
            if(EXISTS "${_dir}")
                list(APPEND _existing "${_dir}")
            endif()
        endforeach()
        set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_property} "${_existing}")
    endif()
endforeach()

target_link_libraries(versor_renderer PUBLIC OpenImageIO::OpenImageIO OpenEXR::OpenEXR Imath::Imath)
