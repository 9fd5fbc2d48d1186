target_sources(versor_scene PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/json_document.cpp ${CMAKE_CURRENT_LIST_DIR}/json_document.h
    ${CMAKE_CURRENT_LIST_DIR}/json_node.cpp ${CMAKE_CURRENT_LIST_DIR}/json_node.h
    ${CMAKE_CURRENT_LIST_DIR}/json_syntax_error.cpp ${CMAKE_CURRENT_LIST_DIR}/json_syntax_error.h
    ${CMAKE_CURRENT_LIST_DIR}/json_text.h
    ${CMAKE_CURRENT_LIST_DIR}/nearest_name.cpp ${CMAKE_CURRENT_LIST_DIR}/nearest_name.h
    ${CMAKE_CURRENT_LIST_DIR}/rotation_text.cpp ${CMAKE_CURRENT_LIST_DIR}/rotation_text.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_error.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_error.h
    ${CMAKE_CURRENT_LIST_DIR}/scene.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_loader.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_loader.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_overrides.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_overrides.h
    ${CMAKE_CURRENT_LIST_DIR}/scene_reading.h
    ${CMAKE_CURRENT_LIST_DIR}/transform_reading.cpp
    ${CMAKE_CURRENT_LIST_DIR}/animation_reading.cpp
    ${CMAKE_CURRENT_LIST_DIR}/light_reading.cpp
    ${CMAKE_CURRENT_LIST_DIR}/material_reading.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emitter_power.cpp
    ${CMAKE_CURRENT_LIST_DIR}/object_reading.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gltf_object_reading.cpp
    ${CMAKE_CURRENT_LIST_DIR}/object_precision.cpp ${CMAKE_CURRENT_LIST_DIR}/object_precision.h
    ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_file.cpp ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_file.h
    ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_accessor.cpp ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_accessor.h
    ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_mesh.cpp ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_mesh.h
    ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_material.cpp ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_material.h
    ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_animation.cpp ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_animation.h
    ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_scene.cpp ${CMAKE_CURRENT_LIST_DIR}/gltf/gltf_scene.h
)
# Debian's TinyGLTF is a shared library (with stb_image for the images inside glTF files).
target_link_libraries(versor_scene PUBLIC nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
