#include "renderer/farm/slurm_client.h"

#include <gtest/gtest.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

TEST(ParseSbatchJobId, TakesTheIdBeforeTheClusterName) {
    EXPECT_EQ(parseSbatchJobId("1234\n"), "1234");
    EXPECT_EQ(parseSbatchJobId("987;cluster-a\n"), "987");
    EXPECT_EQ(parseSbatchJobId("  42  "), "42");
}

TEST(ParseSbatchJobId, RejectsTextWithoutAnId) {
    EXPECT_THROW(parseSbatchJobId(""), Error);
    EXPECT_THROW(parseSbatchJobId("Submitted batch job 12\n"), Error);
    try {
        parseSbatchJobId("sbatch: error: oops");
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("sbatch: error: oops"), std::string::npos) << e.what();
    }
}

TEST(ParseSqueueTasks, ExpandsRunningTasksAndPendingGroups) {
    const auto tasks = parseSqueueTasks("41_0\n41_3\n41_[4-6,9%2]\n42_[1]\n43\nnot a job\n41_[x]\n");
    ASSERT_EQ(tasks.size(), 2u);
    EXPECT_EQ(tasks.at("41"), (std::set<std::size_t>{0, 3, 4, 5, 6, 9}));
    EXPECT_EQ(tasks.at("42"), (std::set<std::size_t>{1}));
    EXPECT_TRUE(parseSqueueTasks("").empty());
}

}  // namespace
}  // namespace versor
