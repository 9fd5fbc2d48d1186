# renderer/batch: `versor batch`'s logic. Job lists, shards, claims on shared output folders,
# the report, and the runner that ties them to renderSequence.
target_sources(versor_batch PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/batch_error.h
    ${CMAKE_CURRENT_LIST_DIR}/job_list.cpp ${CMAKE_CURRENT_LIST_DIR}/job_list.h
    ${CMAKE_CURRENT_LIST_DIR}/shard.cpp ${CMAKE_CURRENT_LIST_DIR}/shard.h
    ${CMAKE_CURRENT_LIST_DIR}/frame_claim.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_claim.h
    ${CMAKE_CURRENT_LIST_DIR}/batch_plan.cpp ${CMAKE_CURRENT_LIST_DIR}/batch_plan.h
    ${CMAKE_CURRENT_LIST_DIR}/plan_file.cpp ${CMAKE_CURRENT_LIST_DIR}/plan_file.h
    ${CMAKE_CURRENT_LIST_DIR}/batch_report.cpp ${CMAKE_CURRENT_LIST_DIR}/batch_report.h
    ${CMAKE_CURRENT_LIST_DIR}/report_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/report_writer.h
    ${CMAKE_CURRENT_LIST_DIR}/batch_runner.cpp ${CMAKE_CURRENT_LIST_DIR}/batch_runner.h
    ${CMAKE_CURRENT_LIST_DIR}/batch_estimate.cpp ${CMAKE_CURRENT_LIST_DIR}/batch_estimate.h
)
