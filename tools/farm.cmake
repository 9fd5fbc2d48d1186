# `versor farm`: a batch as a Slurm array job, its status, recovery and merged report
# (renderer/farm/ holds the logic).
target_sources(versor PRIVATE ${CMAKE_CURRENT_LIST_DIR}/farm_command.cpp ${CMAKE_CURRENT_LIST_DIR}/farm_command.h)
