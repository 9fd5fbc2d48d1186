# The `versor` executable: one thin main that dispatches to a file per subcommand.
add_executable(versor
    versor_main.cpp
    command_line_errors.cpp command_line_errors.h
    render_command.cpp render_command.h
    inspect_command.cpp inspect_command.h
    inspect_great_arcs.cpp inspect_great_arcs.h
    readable_number.cpp readable_number.h
    name_choice.h
    frame_selection.cpp frame_selection.h
    gltf_options.cpp gltf_options.h
    progress_display.cpp progress_display.h
    interrupt.cpp interrupt.h
    denoise_command.cpp denoise_command.h
)
target_include_directories(versor PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(versor PRIVATE versor_renderer CLI11::CLI11)
include(${CMAKE_CURRENT_SOURCE_DIR}/override_options.cmake)

# Each job subcommand lists its own sources (tools/<name>.cmake), so they can grow apart.
foreach(command turntable batch compare farm)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${command}.cmake)
endforeach()

# Regenerates renderer/integrator/ggx_albedo_table.inc (see the program's comment); not installed.
add_executable(generate_ggx_albedo_table generate_ggx_albedo_table.cpp)
target_include_directories(generate_ggx_albedo_table PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(generate_ggx_albedo_table PRIVATE versor_renderer)

# Regenerates renderer/integrator/dielectric_albedo_table.inc (see the program's comment); not installed.
add_executable(generate_dielectric_albedo_table generate_dielectric_albedo_table.cpp)
target_include_directories(generate_dielectric_albedo_table PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(generate_dielectric_albedo_table PRIVATE versor_renderer)
