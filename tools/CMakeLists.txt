# The `versor` executable: one thin main that dispatches to a file per subcommand.
add_executable(versor
    versor_main.cpp
)
target_link_libraries(versor PRIVATE versor_renderer CLI11::CLI11)
