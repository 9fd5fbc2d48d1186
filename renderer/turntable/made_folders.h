// The folders `versor turntable` makes for the scene file and the frames, removed again unless
// the run gets far enough to keep them: a turntable that fails leaves no empty folders behind.
#pragma once

#include <filesystem>
#include <vector>

namespace versor {

class MadeFolders {
public:
    MadeFolders() = default;
    MadeFolders(const MadeFolders&) = delete;
    MadeFolders& operator=(const MadeFolders&) = delete;

    /// Makes `folder` and the folders above it that are missing, and checks it is writable.
    /// `folder` must not be empty (the current folder is "."). Throws IoError naming it when it
    /// cannot be made, or is not writable (then it is removed with the others unless kept).
    void make(const std::filesystem::path& folder);
    /// Keeps every folder made so far.
    void keep();
    /// Removes, with what is in them, the folders made and not kept, the last made first.
    ~MadeFolders();

private:
    // The first missing folder of each make(): removing it removes the whole chain made.
    std::vector<std::filesystem::path> m_made;
};

}  // namespace versor
