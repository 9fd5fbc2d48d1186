# Tests of renderer/compare.
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/image_metrics_test.cpp
)
