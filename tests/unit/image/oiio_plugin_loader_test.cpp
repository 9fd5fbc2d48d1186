#include "renderer/image/oiio_plugin_loader.h"

#include <dlfcn.h>
#include <gnu/libc-version.h>
#include <stdlib.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;

// The message loadOiioPlugin throws for `candidates`, failing the test if it loads one.
std::string loadError(const std::vector<std::filesystem::path>& candidates) {
    try {
        loadOiioPlugin(candidates);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an Error";
    return {};
}

TEST(OiioPluginLoader, TheBuiltModuleLoadsWithTheCurrentInterface) {
    const OiioPluginApi& api = oiioPlugin();
    EXPECT_EQ(api.abiVersion, kOiioPluginAbiVersion);
    ASSERT_NE(api.readImage, nullptr);
    OiioDecodedImage decoded;
    api.readImage("/nonexistent/versor/image.png", ColorEncoding::Auto, decoded);
    EXPECT_FALSE(decoded.ok);
    EXPECT_FALSE(decoded.error.empty());
}

TEST(OiioPluginLoader, EnvironmentVariableComesFirstThenTheExecutablesFolder) {
    ::setenv("VERSOR_OIIO_PLUGIN", "/opt/elsewhere/libversor_oiio.so", 1);
    const std::vector<std::filesystem::path> withVariable = oiioPluginCandidates();
    ::unsetenv("VERSOR_OIIO_PLUGIN");
    const std::vector<std::filesystem::path> without = oiioPluginCandidates();
    ASSERT_GE(withVariable.size(), 2u);
    EXPECT_EQ(withVariable[0], "/opt/elsewhere/libversor_oiio.so");
    ASSERT_EQ(without.size(), withVariable.size() - 1);
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe");
    EXPECT_EQ(without[0], executable.parent_path() / kOiioPluginFileName);
}

TEST(OiioPluginLoader, MissingModuleIsAnErrorNamingEveryPlaceTried) {
    const TempDir dir;
    const std::string message = loadError({dir.file("a.so"), dir.file("b.so")});
    EXPECT_NE(message.find(kOiioPluginFileName), std::string::npos) << message;
    EXPECT_NE(message.find(dir.file("a.so") + " (no such file)"), std::string::npos) << message;
    EXPECT_NE(message.find(dir.file("b.so") + " (no such file)"), std::string::npos) << message;
    EXPECT_NE(loadError({}).find("no place to look"), std::string::npos);
}

TEST(OiioPluginLoader, FileThatIsNoModuleIsSkippedWithDlopensReason) {
    const TempDir dir;
    std::ofstream(dir.file("fake.so")) << "not a shared library";
    const std::string message = loadError({dir.file("fake.so")});
    EXPECT_NE(message.find(dir.file("fake.so") + " ("), std::string::npos) << message;
    EXPECT_EQ(message.find("no such file"), std::string::npos) << message;
}

TEST(OiioPluginLoader, LibraryWithoutTheEntryPointIsRefused) {
    // libc is a real shared object without versorOiioPluginApi. (Found from a function that
    // AddressSanitizer does not intercept: dlopen's address would be its interceptor's, in the
    // test executable, which glibc refuses to load.)
    Dl_info info{};
    ASSERT_NE(dladdr(reinterpret_cast<void*>(&gnu_get_libc_version), &info), 0);
    const std::string message = loadError({info.dli_fname});
    EXPECT_NE(message.find("no versorOiioPluginApi function"), std::string::npos) << message;
}

TEST(OiioPluginLoader, FirstLoadableCandidateWins) {
    const TempDir dir;
    const std::vector<std::filesystem::path> builtIn = oiioPluginCandidates();
    std::vector<std::filesystem::path> candidates = {dir.file("missing.so")};
    candidates.insert(candidates.end(), builtIn.begin(), builtIn.end());
    EXPECT_EQ(loadOiioPlugin(candidates).abiVersion, kOiioPluginAbiVersion);
}

}  // namespace
}  // namespace versor
