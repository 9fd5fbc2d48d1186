# renderer/farm: `versor farm`'s logic. The farm folder and its job.json, the Slurm array script,
# sbatch and squeue as programs, the task attempts' reports, the job's state from disk and
# reports, the folder read back, submission and recovery, and the merged report.
target_sources(versor_farm PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/farm_error.h
    ${CMAKE_CURRENT_LIST_DIR}/farm_job.cpp ${CMAKE_CURRENT_LIST_DIR}/farm_job.h
    ${CMAKE_CURRENT_LIST_DIR}/job_script.cpp ${CMAKE_CURRENT_LIST_DIR}/job_script.h
    ${CMAKE_CURRENT_LIST_DIR}/slurm_client.cpp ${CMAKE_CURRENT_LIST_DIR}/slurm_client.h
    ${CMAKE_CURRENT_LIST_DIR}/task_attempt.cpp ${CMAKE_CURRENT_LIST_DIR}/task_attempt.h
    ${CMAKE_CURRENT_LIST_DIR}/farm_state.cpp ${CMAKE_CURRENT_LIST_DIR}/farm_state.h
    ${CMAKE_CURRENT_LIST_DIR}/loaded_farm.cpp ${CMAKE_CURRENT_LIST_DIR}/loaded_farm.h
    ${CMAKE_CURRENT_LIST_DIR}/farm_submission.cpp ${CMAKE_CURRENT_LIST_DIR}/farm_submission.h
    ${CMAKE_CURRENT_LIST_DIR}/merged_report.cpp ${CMAKE_CURRENT_LIST_DIR}/merged_report.h
)
