// Deciding whether `versor render --resume` may skip a frame because its file is already there
// and right: the file must be a readable OpenEXR image in every pixel, written for exactly the
// settings of this render (its "versor:renderKey" header attribute, a hash of everything that
// affects the pixels, equals the render's). Anything else is rendered again. A picture frame
// (.png, .jpg, .tif) records no render key: any non-empty regular file under its name counts as
// complete (the atomic writer never leaves a partial one there), whatever settings made it. Also lists the
// temporaries a killed writer left beside the frames (see renderer/image/atomic_file.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/sequence/output_pattern.h"

namespace versor {

/// The name of the string header attribute holding a frame's render key.
inline constexpr const char* kRenderKeyAttribute = "versor:renderKey";

/// What an existing output file means for a resumed render.
enum class FrameState {
    /// No file (or a dangling symbolic link) under the frame's name: render it.
    Missing,
    /// A complete OpenEXR file with the expected render key: skip it.
    Complete,
    /// Something that is not a complete OpenEXR image (not an EXR at all, cut short, unreadable,
    /// a folder): render it again.
    Partial,
    /// A readable OpenEXR header whose render key is missing or different (other settings, an
    /// older Versor, another program): render it again.
    Stale,
};

/// The state of one frame's file and why, for messages.
struct FrameStatus {
    FrameState state = FrameState::Missing;
    /// Plain words without the path, e.g. "cut short or damaged: Unexpected end of file".
    std::string reason;

    /// Whether --resume may skip the frame.
    bool isComplete() const { return state == FrameState::Complete; }
};

/// "missing", "complete", "partial" or "stale".
const char* frameStateName(FrameState state);

/// Inspects the file at `exrPath`. Checks, in this order: the file exists (else Missing); it is
/// a regular file that opens as OpenEXR (else Partial); its header has a string
/// kRenderKeyAttribute equal to `expectedRenderKey` (else Stale; an empty expected key matches
/// nothing); every channel of every pixel of every part and level reads without error, i.e.
/// the file is not cut short (else Partial). For a picture path (isPictureFramePath()) a
/// non-empty regular file is Complete and the key is not looked at. Pixels are read a strip at a time, so memory stays
/// small for any frame size. Only `exrPath` itself is looked at: a temporary of the atomic
/// writer beside it never makes a frame Complete. Never throws for anything about the file;
/// every problem becomes a state with its reason.
FrameStatus inspectExistingFrame(const std::string& exrPath, std::string_view expectedRenderKey);

/// The files in `pattern`'s folder that AtomicFile created for one of the pattern's frames and
/// never committed (parseAtomicTemporaryName(), any frame the pattern can name), sorted by
/// name. Each is what a killed or crashed writer left, or one still writing (in another
/// process, possibly on another machine sharing the folder): removeStaleTemporaries()
/// (stale_temporaries.h) decides which may go. A missing folder has none.
/// Throws IoError(folder, reason) if the folder exists but cannot be listed.
std::vector<std::filesystem::path> leftoverTemporaries(const OutputPattern& pattern);

/// What an AtomicFile temporary's name says about it.
struct AtomicTemporaryName {
    /// The file name it was to be renamed to.
    std::string target;
    /// The writer's machine (thisMachineToken(), core/this_machine.h); empty in the older form
    /// of the name, which did not record it.
    std::string machine;
    /// The writer's process id.
    std::int64_t pid = 0;
};

/// What `fileName` (no folder) says when it has the form AtomicFile gives its temporaries:
/// ".<target>.<machine>-<pid>-<n>.tmp" (machine 8 hex digits, pid and n decimal) or the older
/// ".<target>.<pid>-<n>.tmp"; nullopt for any other name.
std::optional<AtomicTemporaryName> parseAtomicTemporaryName(std::string_view fileName);

}  // namespace versor
