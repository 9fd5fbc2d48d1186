// A gtest expectation shared by the unit tests: that a call throws versor::Error whose message
// contains some words, the way users see errors (the message is what they read).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "renderer/core/error.h"

namespace versor::test {

/// Expects `f()` to throw versor::Error (or a subclass) whose what() contains `needle`.
template <typename F>
void expectErrorContaining(F&& f, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "no exception; expected one mentioning \"" << needle << "\"";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

}  // namespace versor::test
