# End-to-end tests of `versor batch` (tests/cli/batch*.sh).
versor_cli_test(batch_scenes_failures_resume_and_bad_input batch)
versor_cli_test(batch_shards_render_every_frame_once batch_shards)
versor_cli_test(batch_concurrent_workers_share_a_folder batch_concurrent)
versor_cli_test(batch_stale_claims_and_interrupt batch_claims)
