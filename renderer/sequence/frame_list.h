// Frame lists: the text a user gives to choose frames of an animation ("1-240x2,300", "--frame
// 12"), turned into the frame numbers to render; the reverse, a compact text for messages and
// summaries; and the check that chosen frames exist in the scene's animation.
//
// Grammar (whitespace is allowed around items, nowhere else):
//
//     list   = item { "," item }
//     item   = frame | frame "-" frame | frame "-" frame "x" step
//     frame  = [ "-" ] digit { digit }          a 32-bit signed integer; leading zeros allowed
//     step   = digit { digit }                  a positive 32-bit integer
//
// "A-B" is every frame from A to B inclusive and needs A <= B; "A-BxS" is A, A+S, A+2S, ...
// up to B (B itself only when S divides B - A). Negative frames are written with a minus:
// "-3", "-5--1", "-10-10x5".
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace versor {

/// The most frames a list may hold, counted as written (before duplicates are removed), so a
/// typo such as "1-2000000000" fails at once instead of allocating gigabytes. An animation has
/// at most as many frames (scene.h's kMaxAnimationFrames), so no longer list can be rendered;
/// the list is made whole, so this also bounds its work (small at the limit, see
/// benchmarks/README.md).
inline constexpr std::size_t kMaxFrameListFrames = 1'000'000;

/// Parses a frame list (grammar in the file comment). The result is in ascending order with
/// duplicates removed, whatever order the items were written in: "5,1-3,2" gives 1, 2, 3, 5.
/// `origin` names the text's source in messages ("--frames", "scene.json: /frames").
/// Throws SequenceError, quoting the text and pointing at the offending character, for an
/// empty list or item, anything outside the grammar, a range that ends before it starts, a step
/// that is not a positive integer, a number beyond 32 bits, or more than kMaxFrameListFrames
/// frames.
std::vector<std::int32_t> parseFrameList(std::string_view text, std::string_view origin = "frame list");

/// A compact text for `frames` that parseFrameList() reads back: runs with a step of 1 become
/// "A-B", runs of three or more with a larger common step become "A-BxS", items are separated
/// by ", " ("1-10, 12-20x2, 31"). Frames are listed in the given order, so for an ascending list
/// without duplicates (what parseFrameList() returns) parsing the text gives the list back
/// exactly; other lists are kept as they are (a descending pair stays two items). After
/// `maxItems` items the rest is shown as ", ..." (the text then no longer parses); an empty
/// list gives "".
std::string formatFrameList(std::span<const std::int32_t> frames,
                            std::size_t maxItems = std::numeric_limits<std::size_t>::max());

/// Throws SequenceError if a frame of `frames` lies outside the animation's frames
/// [first, last], naming the first such frame of the list (and how many others there are), e.g.
/// `--frames "0-300": frame 0 is outside the animation's frames 1-240 (61 frames of the list
/// are: 0, 241-300)`. `text` is the list as the user wrote it, quoted in the message (may be
/// empty). Throws Error if first > last.
void checkFramesInRange(std::span<const std::int32_t> frames, std::int32_t first, std::int32_t last,
                        std::string_view text = {}, std::string_view origin = "frame list");

}  // namespace versor
