target_sources(versor_renderer PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/bounds3f.h
    ${CMAKE_CURRENT_LIST_DIR}/triangle_mesh.cpp ${CMAKE_CURRENT_LIST_DIR}/triangle_mesh.h
    ${CMAKE_CURRENT_LIST_DIR}/shapes.cpp ${CMAKE_CURRENT_LIST_DIR}/shapes.h
    ${CMAKE_CURRENT_LIST_DIR}/device.cpp ${CMAKE_CURRENT_LIST_DIR}/device.h
    ${CMAKE_CURRENT_LIST_DIR}/prototype.cpp ${CMAKE_CURRENT_LIST_DIR}/prototype.h
    ${CMAKE_CURRENT_LIST_DIR}/instanced_scene.cpp ${CMAKE_CURRENT_LIST_DIR}/instanced_scene.h
    ${CMAKE_CURRENT_LIST_DIR}/hit.h
    ${CMAKE_CURRENT_LIST_DIR}/ray.h
    ${CMAKE_CURRENT_LIST_DIR}/ray_offset.h
)
target_link_libraries(versor_renderer PUBLIC embree tinyobjloader::tinyobjloader)
