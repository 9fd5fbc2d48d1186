// The scenes a batch renders, in order, each with its own overrides: from scene paths, folders
// and globs given on the command line, and from job files.
//
// A job file holds one job per line: a scene path (or a folder, or a glob) and optional
// overrides written as on the command line of `versor render`:
//
//     # jobs.txt: the nightly turntables
//     scenes/a.json --frames 1-24x2 --spp 16
//     "scenes/with space.json" --resolution 320x240 -o renders/ws.####.exr
//     scenes/tests/*.json --spp 4
//
// A '#' outside quotes starts a comment; blank lines are ignored; a word may be quoted with
// '...' or "..." (inside double quotes a backslash escapes '"' and '\'). Options: --frames LIST,
// --frame N, --spp N, --noise-threshold E, --min-spp N, --time-limit S, --resolution WxH, --threads N, --seed N,
// --max-depth N, -o/--output PATH, --view V, --exposure EV, --denoise on|temporal|off, and for a
// glTF file --gltf-scene, --camera, --animation (each a name or an index) and --fps F,
// as `--spp 16` or `--spp=16`. Relative paths (scenes and outputs) are relative to the job
// file's folder. A folder stands for the scene files (*.json, *.gltf, *.glb) directly in it and a glob for the files
// it matches, each sorted by name. The same options on the batch's command line are defaults for
// every job: a line's own option wins, field by field (see planBatch()).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/scene/scene_overrides.h"

namespace versor {

/// One scene to render and the overrides that belong to it alone.
struct BatchJob {
    /// The scene file as it is opened (a job file's relative path joined to its folder).
    std::string scenePath;
    /// Where the job came from, for messages: "jobs.txt:3" or "command line".
    std::string origin;
    /// The job's own overrides (a job file line's options; empty for a command-line scene).
    SceneOverrides overrides;
};

/// The scene files `argument` names: itself if it is a file; the *.json, *.gltf and *.glb files
/// directly in it if it is a folder; the files it matches if it holds a glob character (*, ? or [). Sorted by name
/// for a folder or a glob. Throws BatchInputError, prefixed by `where` ("jobs.txt:3: " or ""),
/// for a path that does not exist, a folder without scenes, or a glob that matches nothing.
std::vector<std::string> expandScenePath(const std::string& argument, std::string_view where = "");

/// Parses the text of a job file (grammar in the file comment) named `displayName` in messages,
/// with relative paths joined to `baseDir`. Checks that every scene it names exists. Throws
/// BatchInputError `displayName:LINE: what was expected, what was found` for an unterminated
/// quote, an unknown option, an option without a value, a bad value, a second scene on a line
/// or a line with options but no scene, a missing scene file and a glTF option (--camera, ...)
/// on a line whose scene is not a glTF file; and for a file without any job.
std::vector<BatchJob> parseJobList(std::string_view text, const std::string& displayName,
                                   const std::filesystem::path& baseDir);

/// Reads and parses the job file at `path` (messages name it as given). Throws IoError for a
/// file that cannot be read and BatchInputError as parseJobList() does. The file becomes an
/// input of the run (core/run_inputs.h), which no output may replace.
std::vector<BatchJob> readJobFile(const std::string& path);

}  // namespace versor
