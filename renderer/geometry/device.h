// The Embree device: the one RTCDevice behind every Embree scene, and the bridge from Embree's
// error callback to Versor's exceptions. Embree reports errors through a C callback, which must
// not throw; it records the first error, and check() (called after every Embree call that can
// fail) turns it into an EmbreeError naming that call.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "renderer/core/error.h"

// Embree's own handle type (embree3/rtcore_device.h), repeated so this header does not pull
// Embree into every file that traces rays.
typedef struct RTCDeviceTy* RTCDevice;

namespace versor {

/// An error Embree reported: the message names the API call, Embree's error code and its text.
class EmbreeError : public Error {
public:
    using Error::Error;
};

/// Owns an RTCDevice (RAII). Not copyable; movable. Scenes made on a device hold a pointer to
/// it and must be destroyed first.
///
/// Threads: no "threads=" is passed. Embree 3 builds with TBB tasks in the calling thread's
/// arena, so a BVH commit made inside the renderer's tbb::task_arena uses the renderer's
/// threads; "threads=N" would instead install a process-wide tbb::global_control and cap every
/// TBB loop in the program (Embree's common/tasking/taskschedulertbb.cpp).
class Device {
public:
    /// Creates the device with Embree's configuration string (empty: Embree's defaults, see
    /// `man rtcNewDevice`). Throws EmbreeError if Embree refuses it.
    explicit Device(const std::string& config = "");
    ~Device();
    Device(Device&& other) noexcept;
    Device& operator=(Device&& other) noexcept;
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    /// Embree's version and the instruction set its kernels run with here, e.g.
    /// "Embree 3.13.5, avx512": the widest native packet Embree reports (16 lanes means its
    /// AVX-512 kernels, 8 AVX or AVX2 as the CPU has, 4 SSE), recorded in every frame.
    std::string description() const;

    /// The raw handle, for the geometry module's Embree calls only.
    RTCDevice handle() const { return m_device; }

    /// Throws EmbreeError "<what>: <code>: <Embree's message>" if Embree reported an error on
    /// any thread since the last check (the first one wins), then forgets it. Thread-safe.
    void check(std::string_view what) const;

    /// As check(what()), calling what() for the text only when there is an error to report: for
    /// checks made once per instance every frame, where formatting a name each time would cost
    /// more than the Embree call checked.
    template <typename What>
    requires std::is_invocable_r_v<std::string, const What&>
    void check(const What& what) const {
        if (std::optional<Failure> failure = takeFailure()) throw toError(what(), *failure);
    }

    /// Where Embree's error callback records; opaque, defined in device.cpp.
    struct ErrorState;

private:
    // An error Embree reported: its RTCError code and its text (possibly empty).
    struct Failure {
        int code = 0;
        std::string message;
    };
    // The error reported on any thread since the last check, or none; forgets it.
    std::optional<Failure> takeFailure() const;
    static EmbreeError toError(std::string_view what, const Failure& failure);

    RTCDevice m_device = nullptr;
    std::unique_ptr<ErrorState> m_errors;
};

}  // namespace versor
