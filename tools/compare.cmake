# `versor compare`: regression image comparison (logic in renderer/compare/).
target_sources(versor PRIVATE ${CMAKE_CURRENT_LIST_DIR}/compare_command.cpp ${CMAKE_CURRENT_LIST_DIR}/compare_command.h)
