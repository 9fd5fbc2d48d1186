# Tests of renderer/batch (and of renderer/scene/scene_overrides, which the batch brought in).
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/batch_test_support.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_overrides_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/job_list_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/shard_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/frame_claim_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/batch_runner_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/plan_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/batch_estimate_test.cpp
)
