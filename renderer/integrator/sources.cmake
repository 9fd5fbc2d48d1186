target_sources(versor_integrator PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/camera.cpp ${CMAKE_CURRENT_LIST_DIR}/camera.h
    ${CMAKE_CURRENT_LIST_DIR}/bsdf.h
    ${CMAKE_CURRENT_LIST_DIR}/bsdf_sample.h
    ${CMAKE_CURRENT_LIST_DIR}/bsdf_checks.h
    ${CMAKE_CURRENT_LIST_DIR}/fresnel.h
    ${CMAKE_CURRENT_LIST_DIR}/ggx_distribution.h
    ${CMAKE_CURRENT_LIST_DIR}/ggx_albedo.cpp ${CMAKE_CURRENT_LIST_DIR}/ggx_albedo.h
    ${CMAKE_CURRENT_LIST_DIR}/table_cell.h
    ${CMAKE_CURRENT_LIST_DIR}/ggx_albedo_table.inc
    ${CMAKE_CURRENT_LIST_DIR}/ggx_albedo_quadrature.cpp ${CMAKE_CURRENT_LIST_DIR}/ggx_albedo_quadrature.h
    ${CMAKE_CURRENT_LIST_DIR}/dielectric_albedo.cpp ${CMAKE_CURRENT_LIST_DIR}/dielectric_albedo.h
    ${CMAKE_CURRENT_LIST_DIR}/dielectric_albedo_table.inc
    ${CMAKE_CURRENT_LIST_DIR}/dielectric_albedo_quadrature.cpp ${CMAKE_CURRENT_LIST_DIR}/dielectric_albedo_quadrature.h
    ${CMAKE_CURRENT_LIST_DIR}/diffuse_bsdf.cpp ${CMAKE_CURRENT_LIST_DIR}/diffuse_bsdf.h
    ${CMAKE_CURRENT_LIST_DIR}/principled_bsdf.cpp ${CMAKE_CURRENT_LIST_DIR}/principled_bsdf.h
    ${CMAKE_CURRENT_LIST_DIR}/rough_dielectric_lobe.cpp ${CMAKE_CURRENT_LIST_DIR}/rough_dielectric_lobe.h
    ${CMAKE_CURRENT_LIST_DIR}/rough_conductor_bsdf.cpp ${CMAKE_CURRENT_LIST_DIR}/rough_conductor_bsdf.h
    ${CMAKE_CURRENT_LIST_DIR}/smooth_dielectric_bsdf.cpp ${CMAKE_CURRENT_LIST_DIR}/smooth_dielectric_bsdf.h
    ${CMAKE_CURRENT_LIST_DIR}/material.h
    ${CMAKE_CURRENT_LIST_DIR}/normal_mapping.cpp ${CMAKE_CURRENT_LIST_DIR}/normal_mapping.h
    ${CMAKE_CURRENT_LIST_DIR}/surface_materials.h
    ${CMAKE_CURRENT_LIST_DIR}/surface_coverage.h
    ${CMAKE_CURRENT_LIST_DIR}/material_hit_filter.cpp ${CMAKE_CURRENT_LIST_DIR}/material_hit_filter.h
    ${CMAKE_CURRENT_LIST_DIR}/sampler_slots.h
    ${CMAKE_CURRENT_LIST_DIR}/lambert.h
    ${CMAKE_CURRENT_LIST_DIR}/multiple_importance.h
    ${CMAKE_CURRENT_LIST_DIR}/russian_roulette.h
    ${CMAKE_CURRENT_LIST_DIR}/shading_step.h
    ${CMAKE_CURRENT_LIST_DIR}/path_tracer.cpp ${CMAKE_CURRENT_LIST_DIR}/path_tracer.h
    ${CMAKE_CURRENT_LIST_DIR}/ray_cone.h
    ${CMAKE_CURRENT_LIST_DIR}/wide_diffuse_shading.cpp ${CMAKE_CURRENT_LIST_DIR}/wide_diffuse_shading.h
    ${CMAKE_CURRENT_LIST_DIR}/wide_area_lights.cpp
)
# The eight-lane kernel is AVX2 code as a whole (renderer/math/lanes.h).
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/wide_diffuse_shading.cpp PROPERTIES
    COMPILE_OPTIONS "${VERSOR_EIGHT_LANE_OPTIONS}")
