# Tests of renderer/compare.
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/channel_set_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/comparison_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_metrics_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/input_pairing_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/report_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/statistical_render_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/statistical_test_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/statistical_verdict_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/thresholds_test.cpp
)
