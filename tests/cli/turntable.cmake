# End-to-end tests of `versor turntable` (tests/cli/turntable*.sh).
versor_cli_test(turntable_scene_frames_and_sheet turntable)
versor_cli_test(turntable_preview turntable_preview)
versor_cli_test(turntable_studio turntable_studio)
foreach(kind missing_obj malformed_obj no_faces single_point bad_axis zero_axis zero_turns bad_resolution
        elevation_range camera_under_ground bad_preview scene_under_a_file frames_under_a_file missing_env
        too_many_turns huge_resolution latin1_model fifo_env infinite_axis bad_up bad_rotate fov_and_focal_length
        bad_margin bad_ground bad_background)
    versor_cli_test(turntable_bad_input.${kind} turntable_bad_input ${kind})
endforeach()
