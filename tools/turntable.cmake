# `versor turntable`: the command line over renderer/turntable.
target_sources(versor PRIVATE ${CMAKE_CURRENT_LIST_DIR}/turntable_command.cpp ${CMAKE_CURRENT_LIST_DIR}/turntable_command.h)
