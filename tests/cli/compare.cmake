# `versor compare` end to end (tests/cli/compare*.sh).
versor_cli_test(compare_agrees_with_idiff compare)
versor_cli_test(compare_sequences_folders_and_reports compare_inputs)
versor_cli_test(compare_bad_input compare_bad_input)
