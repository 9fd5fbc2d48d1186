# The code follows .clang-format (scripts/setup.sh installs clang-format). A file clang-format
# would change fails the test with the place and the change; `clang-format -i FILE` fixes it.
find_program(VERSOR_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(NOT VERSOR_CLANG_FORMAT)
    set(VERSOR_CLANG_FORMAT clang-format)  # not found: the test fails, saying so
endif()
add_test(NAME format.clang_format
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR} ${VERSOR_CLANG_FORMAT})
set_tests_properties(format.clang_format PROPERTIES LABELS format TIMEOUT 120)
