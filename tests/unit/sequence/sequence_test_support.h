// Shared by the sequence tests: running a call that must throw a SequenceError and returning it,
// so tests can assert on the message, the column and the caret.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "renderer/sequence/sequence_error.h"

namespace versor::test {

/// Runs `call` and returns the SequenceError it throws; fails the test (and returns an empty
/// error) if it throws nothing or something else.
template <typename Call>
SequenceError sequenceErrorOf(Call&& call) {
    try {
        std::forward<Call>(call)();
    } catch (const SequenceError& e) {
        return e;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected a SequenceError, got: " << e.what();
        return SequenceError("", "", 0, "");
    }
    ADD_FAILURE() << "expected a SequenceError, nothing was thrown";
    return SequenceError("", "", 0, "");
}

/// The first line of an error message (without the caret excerpt).
inline std::string firstLine(const std::string& message) { return message.substr(0, message.find('\n')); }

}  // namespace versor::test
