target_sources(versor_core PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/command_line.cpp ${CMAKE_CURRENT_LIST_DIR}/command_line.h
    ${CMAKE_CURRENT_LIST_DIR}/error.cpp ${CMAKE_CURRENT_LIST_DIR}/error.h
    ${CMAKE_CURRENT_LIST_DIR}/input_file.cpp ${CMAKE_CURRENT_LIST_DIR}/input_file.h
    ${CMAKE_CURRENT_LIST_DIR}/json_output.h
    ${CMAKE_CURRENT_LIST_DIR}/json_field_reader.h
    ${CMAKE_CURRENT_LIST_DIR}/exception_message.cpp ${CMAKE_CURRENT_LIST_DIR}/exception_message.h
    ${CMAKE_CURRENT_LIST_DIR}/usage_error.h
    ${CMAKE_CURRENT_LIST_DIR}/seconds_since.h
    ${CMAKE_CURRENT_LIST_DIR}/file_extension.h
    ${CMAKE_CURRENT_LIST_DIR}/available_memory.cpp ${CMAKE_CURRENT_LIST_DIR}/available_memory.h
    ${CMAKE_CURRENT_LIST_DIR}/process_runner.cpp ${CMAKE_CURRENT_LIST_DIR}/process_runner.h
    ${CMAKE_CURRENT_LIST_DIR}/number_list.cpp ${CMAKE_CURRENT_LIST_DIR}/number_list.h
)
target_sources(versor_core PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/caret_excerpt.cpp ${CMAKE_CURRENT_LIST_DIR}/caret_excerpt.h
    ${CMAKE_CURRENT_LIST_DIR}/fingerprint.cpp ${CMAKE_CURRENT_LIST_DIR}/fingerprint.h
    ${CMAKE_CURRENT_LIST_DIR}/output_target.cpp ${CMAKE_CURRENT_LIST_DIR}/output_target.h
    ${CMAKE_CURRENT_LIST_DIR}/run_inputs.cpp ${CMAKE_CURRENT_LIST_DIR}/run_inputs.h
    ${CMAKE_CURRENT_LIST_DIR}/this_machine.cpp ${CMAKE_CURRENT_LIST_DIR}/this_machine.h
    ${CMAKE_CURRENT_LIST_DIR}/utc_timestamp.cpp ${CMAKE_CURRENT_LIST_DIR}/utc_timestamp.h
    ${CMAKE_CURRENT_LIST_DIR}/diagnostic.cpp ${CMAKE_CURRENT_LIST_DIR}/diagnostic.h
    ${CMAKE_CURRENT_LIST_DIR}/warnings.cpp ${CMAKE_CURRENT_LIST_DIR}/warnings.h
    ${CMAKE_CURRENT_LIST_DIR}/duration_text.cpp ${CMAKE_CURRENT_LIST_DIR}/duration_text.h
    ${CMAKE_CURRENT_LIST_DIR}/denormals_flushed_to_zero.h
    ${CMAKE_CURRENT_LIST_DIR}/plural.h
)
# fmt for every message; nlohmann_json for JSON output and the JSON field reader.
target_link_libraries(versor_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json)
