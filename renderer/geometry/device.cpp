#include "renderer/geometry/device.h"

#include <mutex>
#include <utility>

#include <embree3/rtcore.h>
#include <fmt/format.h>

namespace versor {

// The first error Embree reported since the last check. Embree may call back from its build
// threads, hence the mutex.
struct Device::ErrorState {
    std::mutex mutex;
    RTCError code = RTC_ERROR_NONE;
    std::string message;
};

namespace {

const char* errorName(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
        case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
        case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
        case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
        case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
        case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
        case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
    }
    return "unknown RTCError";
}

// Runs inside Embree's C API: record, never throw, never print.
void recordError(void* userPtr, RTCError code, const char* message) noexcept {
    auto* state = static_cast<Device::ErrorState*>(userPtr);
    try {
        const std::lock_guard lock(state->mutex);
        if (state->code != RTC_ERROR_NONE) return;
        state->code = code;
        state->message = message ? message : "";
    } catch (...) {
        // Out of memory while copying the message: the code alone still gets reported.
        state->code = code;
    }
}

}  // namespace

Device::Device(const std::string& config) : m_errors(std::make_unique<ErrorState>()) {
    m_device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
    if (!m_device)
        throw EmbreeError(fmt::format("rtcNewDevice(\"{}\"): {}", config, errorName(rtcGetDeviceError(nullptr))));
    rtcSetDeviceErrorFunction(m_device, recordError, m_errors.get());
}

Device::~Device() {
    if (m_device) rtcReleaseDevice(m_device);
}

Device::Device(Device&& other) noexcept
    : m_device(std::exchange(other.m_device, nullptr)), m_errors(std::move(other.m_errors)) {}

Device& Device::operator=(Device&& other) noexcept {
    if (this != &other) {
        if (m_device) rtcReleaseDevice(m_device);
        m_device = std::exchange(other.m_device, nullptr);
        m_errors = std::move(other.m_errors);
    }
    return *this;
}

void Device::check(std::string_view what) const {
    if (std::optional<Failure> failure = takeFailure()) throw toError(what, *failure);
}

std::optional<Device::Failure> Device::takeFailure() const {
    if (!m_device) return std::nullopt;  // moved from: nothing can have failed
    // Embree also keeps a per-thread code; read it so it cannot leak into a later check.
    const RTCError threadCode = rtcGetDeviceError(m_device);
    RTCError code;
    std::string message;
    {
        const std::lock_guard lock(m_errors->mutex);
        code = std::exchange(m_errors->code, RTC_ERROR_NONE);
        message = std::exchange(m_errors->message, {});
    }
    if (code == RTC_ERROR_NONE) code = threadCode;
    if (code == RTC_ERROR_NONE) return std::nullopt;
    return Failure{static_cast<int>(code), std::move(message)};
}

EmbreeError Device::toError(std::string_view what, const Failure& failure) {
    const char* name = errorName(static_cast<RTCError>(failure.code));
    return EmbreeError(failure.message.empty() ? fmt::format("{}: {}", what, name)
                                               : fmt::format("{}: {}: {}", what, name, failure.message));
}

std::string Device::description() const {
    const auto property = [&](RTCDeviceProperty p) { return rtcGetDeviceProperty(m_device, p); };
    const char* isa = "sse";
    if (property(RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED))
        isa = "avx512";
    else if (property(RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED))
        isa = __builtin_cpu_supports("avx2") ? "avx2" : "avx";
    else if (__builtin_cpu_supports("sse4.2"))
        isa = "sse4.2";
    return fmt::format("Embree {}.{}.{}, {}", property(RTC_DEVICE_PROPERTY_VERSION_MAJOR),
                       property(RTC_DEVICE_PROPERTY_VERSION_MINOR), property(RTC_DEVICE_PROPERTY_VERSION_PATCH), isa);
}

}  // namespace versor
