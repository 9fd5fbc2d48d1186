# The frame-sequence helpers: frame lists, output path patterns, resume checks.
target_sources(versor_sequence PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/frame_file_format.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_file_format.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_list.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_list.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_resume.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_resume.h
    ${CMAKE_CURRENT_LIST_DIR}/output_pattern.cpp ${CMAKE_CURRENT_LIST_DIR}/output_pattern.h
    ${CMAKE_CURRENT_LIST_DIR}/stale_temporaries.cpp ${CMAKE_CURRENT_LIST_DIR}/stale_temporaries.h
    ${CMAKE_CURRENT_LIST_DIR}/sequence_error.cpp ${CMAKE_CURRENT_LIST_DIR}/sequence_error.h
)
target_link_libraries(versor_sequence PUBLIC fmt::fmt OpenEXR::OpenEXR)
