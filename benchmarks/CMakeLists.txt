# Google Benchmark programs (not tests): run them by hand, they print ratios.

# The rotation library against Imath's Quat (see README.md). Not registered with ctest.
add_executable(quaternion_benchmark quaternion_benchmark.cpp)
target_link_libraries(quaternion_benchmark PRIVATE versor_renderer benchmark::benchmark Imath::Imath)
target_compile_definitions(quaternion_benchmark PRIVATE VERSOR_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Renderer samples/s and rays/s against raw Embree on the rays the renderer traces (see
# README.md). Defines rtcIntersect1/rtcOccluded1 itself, to record rays, so it must link to a
# shared libembree3 (Debian's). Not registered with ctest.
add_executable(render_benchmark render_benchmark.cpp render_dense_mesh.cpp render_dense_mesh.h
    render_embree_replay.cpp render_embree_replay.h render_ray_recorder.cpp render_ray_recorder.h)
target_link_libraries(render_benchmark PRIVATE versor_renderer embree TBB::tbb fmt::fmt CLI11::CLI11 ${CMAKE_DL_LIBS})
target_include_directories(render_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(render_benchmark PRIVATE VERSOR_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
    VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Per-frame animation update (interpolation, instance transforms, top-level commit) against render
# time on 100 moving instances of a 1M-triangle mesh, and instancing's memory (see README.md).
# Defines rtcCommitScene/rtcCommitGeometry itself, to time the commits inside the frame loop, so
# it must link to a shared libembree3 (Debian's). Not registered with ctest.
add_executable(animation_benchmark animation_benchmark.cpp animation_child_process.cpp animation_child_process.h
    animation_commit_timer.cpp animation_commit_timer.h animation_grid_scene.cpp animation_grid_scene.h
    animation_raw_top_level.cpp animation_raw_top_level.h render_dense_mesh.cpp render_dense_mesh.h)
target_link_libraries(animation_benchmark PRIVATE versor_renderer embree TBB::tbb fmt::fmt CLI11::CLI11 ${CMAKE_DL_LIBS})
target_include_directories(animation_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(animation_benchmark PRIVATE VERSOR_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Loading a large glTF against the same OBJ, and a glTF animation's per-frame update (issue 19).
add_executable(gltf_benchmark gltf_benchmark.cpp animation_child_process.cpp animation_child_process.h)
target_link_libraries(gltf_benchmark PRIVATE versor_renderer fmt::fmt CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(gltf_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
