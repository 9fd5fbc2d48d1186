# The one Versor library. Each module lists its own sources in renderer/<module>/sources.cmake,
# so modules can be added without touching each other's lists.
add_library(versor_renderer STATIC)
target_include_directories(versor_renderer PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(versor_renderer PUBLIC fmt::fmt)

configure_file(core/version.h.in ${PROJECT_BINARY_DIR}/generated/renderer/core/version.h @ONLY)

foreach(module core math sampling scene geometry image film lights integrator render)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}/sources.cmake)
endforeach()
