# One gtest binary for every unit, property and bad-input test; gtest_discover_tests registers
# each test case with ctest so `ctest -R Quaternion` works. Test sources are listed per area in
# tests/unit/<area>/sources.cmake.
include(GoogleTest)

add_executable(unit_tests)
target_link_libraries(unit_tests PRIVATE versor_renderer GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(area core math animation sequence sampling scene geometry image denoise film lights integrator render compare batch turntable farm)
    include(${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/sources.cmake)
endforeach()
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# The command line itself, as a user runs it.
add_test(NAME cli.help COMMAND versor --help)
add_test(NAME cli.version COMMAND versor --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^versor ${PROJECT_VERSION}")
add_test(NAME cli.unknown_flag_is_usage_error COMMAND versor --no-such-flag)
set_tests_properties(cli.unknown_flag_is_usage_error PROPERTIES WILL_FAIL TRUE)
add_subdirectory(cli)
# The renderer's module layering, checked on every #include.
add_subdirectory(layering)
# The image regression suite: renders checked against references with `versor compare`.
add_subdirectory(regression)
# The eight-lane objects define only eight-lane code.
add_subdirectory(eight_lanes)
# The code follows .clang-format.
add_subdirectory(format)
# The one-lane build (no eight-lane code) renders the same images.
add_subdirectory(one_lane)
# Tests on a private one-node Slurm cluster (label slurm): the farm subcommand's real-cluster tests.
add_subdirectory(slurm)
