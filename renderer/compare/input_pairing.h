// Pairing a comparison's inputs into (frame, test file, reference file) pairs. The two inputs
// are of the same kind:
//   - two files: one pair;
//   - two frame patterns ("renders/a.####.exr" and "ref/a.####.exr", rules of
//     renderer/sequence/output_pattern.h): the files of each folder the pattern names, matched
//     by frame number (so "a.007.exr" and "a.0007.exr" are the same frame);
//   - two folders: the image files under each (recursively; hidden files, such as AtomicFile's
//     temporaries, skipped), matched by relative name, where a name whose number before the
//     extension is set off by '.' or '_' ("shot.0007.exr", "shot_0007.exr", "0007.exr") is a
//     frame of a sequence and matched by that number; "light5.exr" is a file of its own.
// A file that one side has and the other lacks becomes a pair with one path empty: the caller
// reports it (it is a failure).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace versor {

/// One comparison to make.
struct ComparePair {
    /// How the pair is named in reports: the relative name ("shots/a.0007.exr") or file name.
    std::string label;
    /// The frame number, for frames of a sequence.
    std::optional<std::int32_t> frame;
    /// Empty when this side lacks the file.
    std::string testPath;
    std::string referencePath;
};

/// The pairs of `test` against `reference` (kinds in the file comment), sorted by name and
/// frame. Throws IoError for an input that does not exist or a folder that cannot be listed,
/// and Error for two inputs of different kinds, an invalid pattern, or inputs without any image.
std::vector<ComparePair> pairInputs(const std::string& test, const std::string& reference);

/// Whether `path`'s file name holds a frame placeholder ('#', "%d", "%0Nd").
bool isFramePattern(const std::string& path);

}  // namespace versor
