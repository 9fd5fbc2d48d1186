# Tests of renderer/turntable (target_sources(unit_tests PRIVATE ...)).
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/contact_sheet_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scene_json_format_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/studio_setup_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/turntable_background_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/turntable_framing_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/turntable_scene_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scene_relative_path_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/made_folders_test.cpp
)
