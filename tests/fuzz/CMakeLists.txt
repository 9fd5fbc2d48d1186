# libFuzzer targets (VERSOR_FUZZ=ON, clang only), one per reader of untrusted bytes; see
# tests/fuzz/README.md. The whole build is compiled with coverage instrumentation
# (-fsanitize=fuzzer-no-link, top-level CMakeLists.txt), usually together with VERSOR_SANITIZE.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VERSOR_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

add_library(versor_fuzz_support STATIC fuzz_support.cpp fuzz_support.h)
target_link_libraries(versor_fuzz_support PUBLIC versor_renderer)

foreach(target fuzz_scene_loader fuzz_obj_mtl fuzz_gltf fuzz_job_list fuzz_frame_list fuzz_exr_resume
               fuzz_exr_compare)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE versor_fuzz_support nlohmann_json::nlohmann_json)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE VERSOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_custom_target(fuzz_targets DEPENDS fuzz_scene_loader fuzz_obj_mtl fuzz_gltf fuzz_job_list fuzz_frame_list
                                       fuzz_exr_resume fuzz_exr_compare)
