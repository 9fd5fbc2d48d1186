# End-to-end tests of `versor farm` without a cluster (a fake sbatch and squeue on PATH); the
# tests on a real one-node Slurm cluster are tests/slurm/farm_*.sh.
versor_cli_test(farm_submit_status_recover_report farm)
versor_cli_test(farm_bad_input farm_bad_input)
versor_cli_test(farm_temporal_pass_over_shards farm_temporal)
