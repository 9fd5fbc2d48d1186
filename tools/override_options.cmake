#The scene - override options shared by `versor batch` and `versor farm submit`.
target_sources(versor PRIVATE ${CMAKE_CURRENT_LIST_DIR} / override_options.cpp ${CMAKE_CURRENT_LIST_DIR} /
               override_options.h)
