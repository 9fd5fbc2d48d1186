# Sources of renderer/turntable (target_sources(versor_turntable PRIVATE ...)).
target_sources(versor_turntable PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/model_bounds.cpp ${CMAKE_CURRENT_LIST_DIR}/model_bounds.h
    ${CMAKE_CURRENT_LIST_DIR}/turntable_framing.cpp ${CMAKE_CURRENT_LIST_DIR}/turntable_framing.h
    ${CMAKE_CURRENT_LIST_DIR}/studio_setup.cpp ${CMAKE_CURRENT_LIST_DIR}/studio_setup.h
    ${CMAKE_CURRENT_LIST_DIR}/turntable_background.cpp ${CMAKE_CURRENT_LIST_DIR}/turntable_background.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_json_format.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_json_format.h
    ${CMAKE_CURRENT_LIST_DIR}/turntable_scene.cpp ${CMAKE_CURRENT_LIST_DIR}/turntable_scene.h)
target_link_libraries(versor_turntable PUBLIC nlohmann_json::nlohmann_json)
target_sources(versor_turntable PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/contact_sheet.cpp ${CMAKE_CURRENT_LIST_DIR}/contact_sheet.h
    ${CMAKE_CURRENT_LIST_DIR}/preview_encoder.cpp ${CMAKE_CURRENT_LIST_DIR}/preview_encoder.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_relative_path.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_relative_path.h
    ${CMAKE_CURRENT_LIST_DIR}/made_folders.cpp ${CMAKE_CURRENT_LIST_DIR}/made_folders.h)
