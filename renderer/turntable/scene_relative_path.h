// The paths a turntable scene file names (the model, the frames, the environment map), written
// relative to the scene file's folder, as scene files resolve them, so that the folder can be
// moved or shared whole.
#pragma once

#include <filesystem>
#include <string>

namespace versor {

/// `path` (relative to the current folder, or absolute) as seen from `folder` (likewise; empty
/// is the current folder), with forward slashes. Absolute when the two share nothing but the
/// root: a path climbing all the way up to "/" helps nobody.
std::string pathSeenFrom(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace versor
