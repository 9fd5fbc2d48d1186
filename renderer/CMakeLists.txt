# The one Versor library. Each module lists its own sources in renderer/<module>/sources.cmake,
# so modules can be added without touching each other's lists.
add_library(versor_renderer STATIC)
target_include_directories(versor_renderer PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(versor_renderer PUBLIC fmt::fmt)

configure_file(core/version.h.in ${PROJECT_BINARY_DIR}/generated/renderer/core/version.h @ONLY)
set(git_revision_header ${PROJECT_BINARY_DIR}/generated/renderer/core/git_revision.h)
add_custom_target(versor_git_revision
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${git_revision_header}
            -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
    BYPRODUCTS ${git_revision_header}
    COMMENT "Recording the git revision")
add_dependencies(versor_renderer versor_git_revision)

foreach(module core math animation sequence sampling scene geometry image film lights integrator render compare batch turntable farm)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}/sources.cmake)
endforeach()
