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
