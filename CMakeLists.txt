cmake_minimum_required(VERSION 3.25)
project(Versor VERSION 0.1.0 DESCRIPTION "An offline path tracer for animated orientations" LANGUAGES CXX)

# A portable Release build unless told otherwise; -march=native only on request, so a binary
# built here runs on any x86-64 machine of the farm.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(VERSOR_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
option(VERSOR_WERROR "Treat compiler warnings as errors" ON)
option(VERSOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VERSOR_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
# Compiles out the eight-lane shading as if the processor had no x86 intrinsics, so that the
# one-lane configuration of a non-x86 build is built and tested here too (tests/one_lane).
option(VERSOR_ONE_LANE_ONLY "Build without eight-lane (AVX2) code, as for a processor without x86 intrinsics" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-adds, even where -march=native makes them available: the eight-lane
# shading (renderer/integrator/wide_diffuse_shading.cpp) must round exactly as the scalar code
# it mirrors, and a native build then renders the same images as the portable one.
add_compile_options(-ffp-contract=off)
if(VERSOR_WERROR)
    add_compile_options(-Werror)
endif()
if(VERSOR_ONE_LANE_ONLY)
    add_compile_definitions(VERSOR_ONE_LANE_ONLY)
endif()
# The options of the translation units that compute eight lanes (renderer/math/lanes.h): AVX2 for
# the whole file, on x86-64 only; empty where there is no eight-lane code. -Wno-psabi: eight
# doubles (64 bytes) passed by value would travel differently with AVX-512, and GCC says so at
# every such function; all of them are compiled with these same options, so no call crosses.
set(VERSOR_EIGHT_LANE_OPTIONS)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT VERSOR_ONE_LANE_ONLY)
    set(VERSOR_EIGHT_LANE_OPTIONS -mavx2 -Wno-psabi)
    # GCC's generic tuning copies a struct by 16-byte pieces, so every copy of an eight-lane
    # vector (a Vector3<Float8> into a returned struct) took two loads and two stores, some of
    # them through general registers; whole registers halve that (benchmarks/README.md).
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag("-mavx2 -mmove-max=256 -mstore-max=256" VERSOR_HAS_MOVE_MAX)
    if(VERSOR_HAS_MOVE_MAX)
        list(APPEND VERSOR_EIGHT_LANE_OPTIONS -mmove-max=256 -mstore-max=256)
    endif()
endif()
if(VERSOR_NATIVE)
    add_compile_options(-march=native)
endif()
# Every object and every link of the build, so that a stack crossing from the library into a
# test or the CLI is checked throughout; an undefined-behaviour report stops the program, so a
# test that triggers one fails instead of printing a line nobody reads.
if(VERSOR_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
# Coverage feedback for libFuzzer in every object; the targets themselves link -fsanitize=fuzzer.
if(VERSOR_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenImageIO REQUIRED)
# OpenColorIO through pkg-config: Debian 12's libopencolorio-dev puts its CMake config straight
# in /usr/share/cmake, where find_package does not look and from where its targets would point at
# /include and /lib; its OpenColorIO.pc is right.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenColorIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
find_package(OpenEXR REQUIRED)
find_package(Imath REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

add_subdirectory(renderer)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
if(VERSOR_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
add_subdirectory(benchmarks)
