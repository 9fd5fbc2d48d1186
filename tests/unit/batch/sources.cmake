# Tests of renderer/batch (and of renderer/scene/scene_overrides, which the batch brought in).
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/scene_overrides_test.cpp
)
