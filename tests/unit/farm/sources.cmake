# Tests of renderer/farm: the job record, the array script (golden text), sbatch/squeue output,
# task reports, the job's state from reports and disk, the merged report.
target_sources(unit_tests PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/farm_job_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/job_script_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/slurm_client_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/task_attempt_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/farm_state_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/merged_report_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/farm_submission_test.cpp
)
