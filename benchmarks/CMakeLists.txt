# Google Benchmark programs (not tests): run them by hand, they print ratios.

# The rotation library against Imath's Quat (see README.md). Not registered with ctest.
add_executable(quaternion_benchmark quaternion_benchmark.cpp)
target_link_libraries(quaternion_benchmark PRIVATE versor_renderer benchmark::benchmark Imath::Imath)
target_compile_definitions(quaternion_benchmark PRIVATE VERSOR_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
