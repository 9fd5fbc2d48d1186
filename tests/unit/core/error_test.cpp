#include "renderer/core/error.h"

#include <gtest/gtest.h>

namespace versor {
namespace {

TEST(IoError, MessageStartsWithThePath) {
    const IoError error("renders/f_0042.exr", "permission denied");
    EXPECT_STREQ(error.what(), "renders/f_0042.exr: permission denied");
}

TEST(MathError, IsAVersorError) {
    try {
        throw MathError("zero quaternion");
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "zero quaternion");
    }
}

}  // namespace
}  // namespace versor
