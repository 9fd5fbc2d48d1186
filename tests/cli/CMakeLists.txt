# End-to-end tests of the `versor` executable: bash scripts that run it as a user does and check
# its exit status, its messages and the files it leaves (see lib.sh). Every test works in its
# own temporary folder. Labels: `cli` for all of them; `slow` for the example-scene renders,
# which CI skips (ctest -LE slow).
find_program(VERSOR_BASH bash)
find_program(VERSOR_OIIOTOOL oiiotool)
if(NOT VERSOR_BASH OR NOT VERSOR_OIIOTOOL)
    message(WARNING "bash or oiiotool (openimageio-tools) not found: the command-line tests are skipped")
    return()
endif()

# versor_cli_test(<name> <script> [args...]): runs tests/cli/<script>.sh VERSOR_EXE args...
function(versor_cli_test name script)
    add_test(NAME cli.${name}
             COMMAND ${VERSOR_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:versor> ${ARGN})
    # Generous: each takes a second or two, but the machine may be busy.
    set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 60)
endfunction()

foreach(kind syntax_error unknown_key missing_material missing_obj missing_environment_map billion_frames
        spin_too_many_turns spot_cone_too_wide noise_threshold_zero noise_threshold_text min_spp_above_spp
        min_spp_without_threshold)
    versor_cli_test(bad_scene.${kind} bad_scene ${kind})
endforeach()

foreach(kind scene_fifo scene_dev_zero inspect_scene_fifo mesh_fifo mtl_fifo texture_dev_urandom environment_fifo
        job_file_fifo plan_fifo turntable_model_fifo compare_fifo)
    versor_cli_test(odd_inputs.${kind} odd_inputs ${kind})
endforeach()

foreach(kind render_huge_resolution scene_huge_resolution batch_huge_resolution batch_spin_fails_alone
        inspect_json_latin1 batch_latin1 compare_json_latin1 mesh_name_too_long)
    versor_cli_test(no_crash.${kind} no_crash ${kind})
endforeach()

# name and argument: zero, missing and signed sides, a third side, a space, six digits, nothing,
# another separator, a reversed range, a zero step.
set(bad_options
    resolution_zero_width --resolution=0x5
    resolution_zero_height --resolution=5x0
    resolution_one_number --resolution=12
    resolution_no_height --resolution=8x
    resolution_negative --resolution=-4x4
    resolution_three_sides --resolution=8x4x2
    resolution_fraction --resolution=8x4.5
    "resolution_leading_space" "--resolution= 8x4"
    resolution_six_digits --resolution=100000x1
    resolution_beyond_the_scene_limit --resolution=70000x1
    resolution_empty --resolution=
    resolution_star --resolution=320*240
    frames_reversed --frames=10-1
    frames_zero_step --frames=1-10x0
    spp_zero --spp=0
    spp_word --spp=two
    noise_threshold_zero --noise-threshold=0
    noise_threshold_negative --noise-threshold=-0.1
    noise_threshold_nan --noise-threshold=nan
    noise_threshold_infinite --noise-threshold=inf
    noise_threshold_above_one --noise-threshold=1.5
    min_spp_zero --min-spp=0
    time_limit_zero --time-limit=0
    time_limit_nan --time-limit=nan
    time_limit_unit --time-limit=10s
    threads_negative --threads=-1
    max_depth_negative --max-depth=-1
    seed_word --seed=banana)
while(bad_options)
    list(POP_FRONT bad_options name argument)
    versor_cli_test(bad_option.${name} bad_option "${argument}")
endwhile()

versor_cli_test(command_line_errors command_line_errors)
versor_cli_test(overrides_reach_the_frame overrides)
versor_cli_test(thread_count_does_not_change_the_image threads)
versor_cli_test(interrupt_leaves_nothing interrupt)
versor_cli_test(output_paths output_paths)
versor_cli_test(pictures pictures)
versor_cli_test(adaptive_sampling_in_every_job adaptive)
versor_cli_test(denoise_in_every_job denoise)
versor_cli_test(temporal_denoise_in_every_job denoise_temporal)

# Every example scene under scenes/ loads and renders at tiny settings.
versor_cli_test(example_scenes_render example_scenes ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.example_scenes_render PROPERTIES LABELS "cli;slow" TIMEOUT 300)
versor_cli_test(sequence_frames_resume_and_interrupt sequence)
versor_cli_test(inspect_prints_poses inspect)
versor_cli_test(gltf_files gltf)
versor_cli_test(inspect_rotations inspect_rotations ${PROJECT_SOURCE_DIR}/scenes)
# Twelve Euler sequences, each inspected and pasted back: about 20 s on a busy machine.
set_tests_properties(cli.inspect_rotations PROPERTIES TIMEOUT 120)

# Each job subcommand registers its own tests (tests/cli/<name>.cmake).
foreach(command turntable batch compare farm)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${command}.cmake)
endforeach()

# Mipmaps keep a distant textured model from sparkling on a turntable.
versor_cli_test(texture_mipmaps texture_mipmaps)
