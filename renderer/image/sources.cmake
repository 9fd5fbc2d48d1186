target_sources(versor_image PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/atomic_file.cpp ${CMAKE_CURRENT_LIST_DIR}/atomic_file.h
    ${CMAKE_CURRENT_LIST_DIR}/display_image_file.cpp ${CMAKE_CURRENT_LIST_DIR}/display_image_file.h
    ${CMAKE_CURRENT_LIST_DIR}/display_transform.cpp ${CMAKE_CURRENT_LIST_DIR}/display_transform.h
    ${CMAKE_CURRENT_LIST_DIR}/exr_file_check.cpp ${CMAKE_CURRENT_LIST_DIR}/exr_file_check.h
    ${CMAKE_CURRENT_LIST_DIR}/exr_header_reader.cpp ${CMAKE_CURRENT_LIST_DIR}/exr_header_reader.h
    ${CMAKE_CURRENT_LIST_DIR}/exr_header_scan.cpp ${CMAKE_CURRENT_LIST_DIR}/exr_header_scan.h
    ${CMAKE_CURRENT_LIST_DIR}/exr_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/exr_writer.h
    ${CMAKE_CURRENT_LIST_DIR}/image.cpp ${CMAKE_CURRENT_LIST_DIR}/image.h
    ${CMAKE_CURRENT_LIST_DIR}/image_reader.cpp ${CMAKE_CURRENT_LIST_DIR}/image_reader.h
    ${CMAKE_CURRENT_LIST_DIR}/mip_pyramid.cpp ${CMAKE_CURRENT_LIST_DIR}/mip_pyramid.h
    ${CMAKE_CURRENT_LIST_DIR}/noisy_colour.h
    ${CMAKE_CURRENT_LIST_DIR}/oiio_plugin_api.h
    ${CMAKE_CURRENT_LIST_DIR}/oiio_plugin_loader.cpp ${CMAKE_CURRENT_LIST_DIR}/oiio_plugin_loader.h
    ${CMAKE_CURRENT_LIST_DIR}/png_encoder.cpp ${CMAKE_CURRENT_LIST_DIR}/png_encoder.h
    ${CMAKE_CURRENT_LIST_DIR}/png_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/png_writer.h
    ${CMAKE_CURRENT_LIST_DIR}/srgb.h
    ${CMAKE_CURRENT_LIST_DIR}/texture.cpp ${CMAKE_CURRENT_LIST_DIR}/texture.h
    ${CMAKE_CURRENT_LIST_DIR}/texture_map.cpp ${CMAKE_CURRENT_LIST_DIR}/texture_map.h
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

# OpenImageIO is not linked into the renderer: it brings some 260 shared libraries that take
# about a second to load at every start. It lives in the module libversor_oiio.so, beside the
# executables, which the renderer loads with dlopen when it first reads an image
# (oiio_plugin_api.h). EXR is written with OpenEXR and PNG with libpng, both small.
add_library(versor_oiio MODULE ${CMAKE_CURRENT_LIST_DIR}/oiio_plugin.cpp ${CMAKE_CURRENT_LIST_DIR}/oiio_plugin_api.h)
target_include_directories(versor_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(versor_oiio PRIVATE OpenImageIO::OpenImageIO fmt::fmt)
set_target_properties(versor_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(versor_image versor_oiio)
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/oiio_plugin_loader.cpp PROPERTIES
                            COMPILE_DEFINITIONS "VERSOR_OIIO_PLUGIN_BUILD_PATH=\"$<TARGET_FILE:versor_oiio>\"")

# The OpenColorIO config, compiled in as a string (display_transform.h): a build tree and an
# installed versor then use the same one and there is no file to lose at run time. Editing the
# config re-runs CMake.
set(_ocio_config ${CMAKE_CURRENT_LIST_DIR}/ocio/versor.ocio)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_ocio_config})
file(READ ${_ocio_config} VERSOR_OCIO_CONFIG)
configure_file(${CMAKE_CURRENT_LIST_DIR}/ocio/versor_ocio_config.h.in
               ${PROJECT_BINARY_DIR}/generated/renderer/image/versor_ocio_config.h @ONLY)
target_link_libraries(versor_image PRIVATE PkgConfig::OpenColorIO)

find_package(PNG REQUIRED)
target_link_libraries(versor_image PUBLIC OpenEXR::OpenEXR Imath::Imath PNG::PNG ${CMAKE_DL_LIBS})
