# Tests of renderer/scene, plus the diagnostic and warning-sink files it added to renderer/core.
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/diagnostic_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/json_document_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/json_node_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/nearest_name_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/principled_loading_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/alpha_loading_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/light_loading_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emitter_power_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/scene_loader_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/animation_loading_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_reading_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/warnings_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gltf_loading_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gltf_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gltf_fuzz_regressions_test.cpp
)
