target_sources(versor_geometry PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/bounds3f.h
    ${CMAKE_CURRENT_LIST_DIR}/triangle_mesh.cpp ${CMAKE_CURRENT_LIST_DIR}/triangle_mesh.h
    ${CMAKE_CURRENT_LIST_DIR}/shapes.cpp ${CMAKE_CURRENT_LIST_DIR}/shapes.h
    ${CMAKE_CURRENT_LIST_DIR}/device.cpp ${CMAKE_CURRENT_LIST_DIR}/device.h
    ${CMAKE_CURRENT_LIST_DIR}/prototype.cpp ${CMAKE_CURRENT_LIST_DIR}/prototype.h
    ${CMAKE_CURRENT_LIST_DIR}/tangent_generation.cpp ${CMAKE_CURRENT_LIST_DIR}/tangent_generation.h
    ${CMAKE_CURRENT_LIST_DIR}/instanced_scene.cpp ${CMAKE_CURRENT_LIST_DIR}/instanced_scene.h
    ${CMAKE_CURRENT_LIST_DIR}/hit.h
    ${CMAKE_CURRENT_LIST_DIR}/hit_filter.h
    ${CMAKE_CURRENT_LIST_DIR}/keyed_context.h
    ${CMAKE_CURRENT_LIST_DIR}/ray.h
    ${CMAKE_CURRENT_LIST_DIR}/ray_offset.h
    ${CMAKE_CURRENT_LIST_DIR}/miss_depth.h
    ${CMAKE_CURRENT_LIST_DIR}/shadow_catch.h
    ${CMAKE_CURRENT_LIST_DIR}/polygon_triangulation.cpp ${CMAKE_CURRENT_LIST_DIR}/polygon_triangulation.h
    ${CMAKE_CURRENT_LIST_DIR}/obj_error.cpp ${CMAKE_CURRENT_LIST_DIR}/obj_error.h
    ${CMAKE_CURRENT_LIST_DIR}/obj_text.cpp ${CMAKE_CURRENT_LIST_DIR}/obj_text.h
    ${CMAKE_CURRENT_LIST_DIR}/obj_scan.cpp ${CMAKE_CURRENT_LIST_DIR}/obj_scan.h
    ${CMAKE_CURRENT_LIST_DIR}/obj_material.h
    ${CMAKE_CURRENT_LIST_DIR}/mtl_reader.cpp ${CMAKE_CURRENT_LIST_DIR}/mtl_reader.h
    ${CMAKE_CURRENT_LIST_DIR}/obj_loader.cpp ${CMAKE_CURRENT_LIST_DIR}/obj_loader.h
)
target_link_libraries(versor_geometry PUBLIC embree tinyobjloader::tinyobjloader PRIVATE TBB::tbb)
