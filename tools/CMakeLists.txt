# The `versor` executable: one thin main that dispatches to a file per subcommand.
add_executable(versor
    versor_main.cpp
    render_command.cpp render_command.h
    inspect_command.cpp inspect_command.h
    frame_selection.cpp frame_selection.h
    progress_display.cpp progress_display.h
    interrupt.cpp interrupt.h
)
target_include_directories(versor PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(versor PRIVATE versor_renderer CLI11::CLI11)
include(${CMAKE_CURRENT_SOURCE_DIR}/override_options.cmake)

# Each job subcommand lists its own sources (tools/<name>.cmake), so they can grow apart.
foreach(command turntable batch compare farm)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${command}.cmake)
endforeach()
