# `versor batch`: many scenes, shards, shared-folder claims (renderer/batch/ holds the logic).
target_sources(versor PRIVATE ${CMAKE_CURRENT_LIST_DIR}/batch_command.cpp ${CMAKE_CURRENT_LIST_DIR}/batch_command.h
    ${CMAKE_CURRENT_LIST_DIR}/batch_dry_run.cpp ${CMAKE_CURRENT_LIST_DIR}/batch_dry_run.h)
