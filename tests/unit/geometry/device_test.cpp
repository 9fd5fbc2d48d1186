#include "renderer/geometry/device.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include <thread>

#include <embree3/rtcore.h>

namespace versor {
namespace {

std::string checkMessage(const Device& device, const char* what) {
    try {
        device.check(what);
    } catch (const EmbreeError& e) {
        return e.what();
    }
    return "";
}

TEST(Device, EmbreeErrorBecomesEmbreeErrorNamingTheCall) {
    Device device;
    // An invalid argument: Embree reports it through the callback instead of crashing.
    EXPECT_EQ(rtcNewGeometry(device.handle(), static_cast<RTCGeometryType>(999)), nullptr);
    EXPECT_EQ(checkMessage(device, "rtcNewGeometry"), "rtcNewGeometry: RTC_ERROR_UNKNOWN: invalid geometry type");
}

TEST(Device, CheckForgetsTheErrorItReported) {
    Device device;
    EXPECT_NO_THROW(device.check("nothing yet"));
    rtcNewGeometry(device.handle(), static_cast<RTCGeometryType>(999));
    EXPECT_THROW(device.check("first"), EmbreeError);
    EXPECT_NO_THROW(device.check("second"));
}

// The per-instance checks of a frame's placement give their text as a function, called only to
// report an error: the same message as check(text), and no formatting when nothing failed.
TEST(Device, CheckWithAFunctionCallsItOnlyForAnError) {
    Device device;
    int calls = 0;
    const auto what = [&] {
        ++calls;
        return std::string("rtcNewGeometry");
    };
    EXPECT_NO_THROW(device.check(what));
    EXPECT_EQ(calls, 0);
    rtcNewGeometry(device.handle(), static_cast<RTCGeometryType>(999));
    try {
        device.check(what);
        ADD_FAILURE() << "the error was not reported";
    } catch (const EmbreeError& e) {
        EXPECT_STREQ(e.what(), "rtcNewGeometry: RTC_ERROR_UNKNOWN: invalid geometry type");
    }
    EXPECT_EQ(calls, 1);
    EXPECT_NO_THROW(device.check(what));  // reported once, then forgotten
    EXPECT_EQ(calls, 1);
}

TEST(Device, FirstErrorWins) {
    Device device;
    RTCScene scene = rtcNewScene(device.handle());
    rtcSetSceneBuildQuality(scene, static_cast<RTCBuildQuality>(77));
    rtcNewGeometry(device.handle(), static_cast<RTCGeometryType>(999));
    EXPECT_EQ(checkMessage(device, "setup"), "setup: RTC_ERROR_UNKNOWN: invalid build quality");
    rtcReleaseScene(scene);
}

TEST(Device, InvalidOperationIsReportedWithItsCode) {
    Device device;
    RTCScene scene = rtcNewScene(device.handle());
    RTCGeometry geometry = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcAttachGeometryByID(scene, geometry, 0);
    device.check("first attach");
    rtcAttachGeometryByID(scene, geometry, 0);
    EXPECT_EQ(checkMessage(device, "rtcAttachGeometryByID"),
              "rtcAttachGeometryByID: RTC_ERROR_INVALID_OPERATION: invalid geometry ID provided");
    rtcReleaseGeometry(geometry);
    rtcReleaseScene(scene);
}

TEST(Device, ErrorsOnOtherThreadsAreSeen) {
    // Embree's own error codes are per thread; the callback makes an error in a build thread
    // visible to whoever checks.
    Device device;
    std::thread([&] { rtcNewGeometry(device.handle(), static_cast<RTCGeometryType>(999)); }).join();
    EXPECT_THROW(device.check("after the worker"), EmbreeError);
}

TEST(Device, RefusedConfigurationIsAnEmbreeError) {
    try {
        Device device("threads=abc");
        FAIL() << "Embree accepted threads=abc";
    } catch (const EmbreeError& e) {
        EXPECT_EQ(std::string(e.what()), "rtcNewDevice(\"threads=abc\"): RTC_ERROR_UNKNOWN");
    }
}

TEST(Device, EmbreeErrorIsAVersorError) {
    Device device;
    rtcNewGeometry(device.handle(), static_cast<RTCGeometryType>(999));
    EXPECT_THROW(device.check("x"), Error);
}

TEST(Device, MovedDeviceKeepsWorking) {
    Device first;
    Device second = std::move(first);
    EXPECT_EQ(first.handle(), nullptr);
    rtcNewGeometry(second.handle(), static_cast<RTCGeometryType>(999));
    EXPECT_THROW(second.check("moved"), EmbreeError);
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

TEST(Device, DescriptionNamesEmbreesVersionAndInstructionSet) {
    const Device device;
    EXPECT_TRUE(
        std::regex_match(device.description(), std::regex(R"(Embree 3\.13\.\d+, (avx512|avx2|avx|sse4\.2|sse))")))
        << device.description();
}

}  // namespace
}  // namespace versor
