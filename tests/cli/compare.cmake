# `versor compare` end to end (tests/cli/compare*.sh).
versor_cli_test(compare_agrees_with_idiff compare)
versor_cli_test(compare_sequences_folders_and_reports compare_inputs)
versor_cli_test(compare_bad_input compare_bad_input)
# Each runs versor and idiff a dozen times, and each run loads OpenImageIO (about a second on a
# busy machine): more than the default minute.
set_tests_properties(cli.compare_agrees_with_idiff cli.compare_sequences_folders_and_reports cli.compare_bad_input
                     PROPERTIES TIMEOUT 240)
