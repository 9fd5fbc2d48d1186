#include "renderer/batch/job_list.h"

#include <glob.h>

#include <algorithm>
#include <optional>
#include <system_error>

#include <fmt/format.h>

#include "renderer/batch/batch_error.h"
#include "renderer/core/input_file.h"
#include "renderer/core/run_inputs.h"

namespace versor {

namespace {

namespace fs = std::filesystem;

// The words of one job file line, quotes removed; a '#' outside quotes ends the line.
std::vector<std::string> splitWords(std::string_view line, std::string_view where) {
    std::vector<std::string> words;
    std::size_t i = 0;
    while (true) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        if (i == line.size() || line[i] == '#') return words;
        std::string word;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') {
            const char c = line[i++];
            if (c != '"' && c != '\'') {
                word += c;
                continue;
            }
            const std::size_t open = i - 1;
            while (i < line.size() && line[i] != c) {
                if (c == '"' && line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == '"' || line[i + 1] == '\\'))
                    ++i;
                word += line[i++];
            }
            if (i == line.size())
                throw BatchInputError(fmt::format("{}the quote {} at column {} is never closed", where, c, open + 1));
            ++i;
        }
        words.push_back(std::move(word));
    }
}

bool hasGlobCharacter(const std::string& path) { return path.find_first_of("*?[") != std::string::npos; }

std::vector<std::string> globMatches(const std::string& pattern, std::string_view where) {
    glob_t matches{};
    const int status = ::glob(pattern.c_str(), GLOB_ERR, nullptr, &matches);
    std::vector<std::string> paths;
    if (status == 0)
        for (std::size_t i = 0; i < matches.gl_pathc; ++i)
            if (fs::is_regular_file(matches.gl_pathv[i])) paths.emplace_back(matches.gl_pathv[i]);
    globfree(&matches);
    if (status == GLOB_NOSPACE)
        throw BatchInputError(fmt::format("{}{}: out of memory expanding the pattern", where, pattern));
    if (paths.empty()) throw BatchInputError(fmt::format("{}{}: no scene file matches this pattern", where, pattern));
    return paths;  // glob() sorts them
}

// One line's job(s): the first word that is not an option is the scene; options may come
// before or after it.
std::vector<BatchJob> parseLine(std::string_view line, const std::string& origin, const fs::path& baseDir) {
    const std::string where = origin + ": ";
    const std::vector<std::string> words = splitWords(line, where);
    if (words.empty()) return {};
    const auto resolve = [&](const std::string& path) {
        return baseDir.empty() || fs::path(path).is_absolute() ? path : (baseDir / path).string();
    };
    std::optional<std::string> scene;
    SceneOverrides overrides;
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string& word = words[i];
        if (word.empty() || word[0] != '-') {
            if (scene)
                throw BatchInputError(fmt::format(
                    "{}expected one scene per line, found a second one, \"{}\", after \"{}\"", where, word, *scene));
            scene = word;
            continue;
        }
        const std::size_t equals = word.find('=');
        const std::string option = word.substr(0, equals);
        std::string value;
        if (equals != std::string::npos) {
            value = word.substr(equals + 1);
        } else if (i + 1 < words.size()) {
            value = words[++i];
        } else {
            throw BatchInputError(
                fmt::format("{}{}: expected a value after it, found the end of the line", where, option));
        }
        if (option == "-o" || option == "--output") value = resolve(value);
        try {
            if (!setOverride(overrides, option, value, where))
                throw BatchInputError(fmt::format(
                    "{}unknown option \"{}\"; expected --frames, --frame, --spp, --noise-threshold, --denoise, "
                    "--min-spp, --time-limit, --resolution, --threads, --seed, --max-depth, -o/--output, --view, "
                    "--exposure, --gltf-scene, --camera, --animation or --fps",
                    where, option));
        } catch (const BatchInputError&) {
            throw;
        } catch (const Error& e) {
            throw BatchInputError(e.what());
        }
    }
    if (!scene) throw BatchInputError(fmt::format("{}expected a scene file on this line, found only options", where));
    try {
        overrides.checkSampleCounts(where);
    } catch (const Error& e) {
        throw BatchInputError(e.what());
    }
    std::vector<BatchJob> jobs;
    for (std::string& path : expandScenePath(resolve(*scene), where)) {
        // A glTF choice for a JSON scene means nothing: refused, as `versor render` refuses it.
        try {
            overrides.gltfChoicesFor(path, where);
        } catch (const Error& e) {
            throw BatchInputError(e.what());
        }
        jobs.push_back({std::move(path), origin, overrides});
    }
    return jobs;
}

// A JSON scene or a glTF file, by its extension (as written: scene.JSON is not one).
bool isSceneFileName(const std::string& path) {
    const std::string extension = fs::path(path).extension().string();
    return extension == ".json" || extension == ".gltf" || extension == ".glb";
}

}  // namespace

std::vector<std::string> expandScenePath(const std::string& argument, std::string_view where) {
    std::error_code error;
    const fs::file_status status = fs::status(argument, error);
    if (fs::is_regular_file(status)) return {argument};
    if (fs::is_directory(status)) {
        std::vector<std::string> paths;
        for (const fs::directory_entry& entry : fs::directory_iterator(argument, error))
            if (isSceneFileName(entry.path().string()) && entry.is_regular_file())
                paths.push_back(entry.path().string());
        if (error)
            throw BatchInputError(fmt::format("{}{}: cannot list this folder: {}", where, argument, error.message()));
        if (paths.empty())
            throw BatchInputError(
                fmt::format("{}{}: this folder holds no scene file (*.json, *.gltf, *.glb)", where, argument));
        std::sort(paths.begin(), paths.end());
        return paths;
    }
    if (fs::exists(status))
        throw BatchInputError(fmt::format("{}{}: expected a scene file, found something else", where, argument));
    if (hasGlobCharacter(argument)) return globMatches(argument, where);
    throw BatchInputError(fmt::format("{}{}: no such scene file", where, argument));
}

std::vector<BatchJob> parseJobList(std::string_view text, const std::string& displayName, const fs::path& baseDir) {
    std::vector<BatchJob> jobs;
    std::size_t lineNumber = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++lineNumber;
        for (BatchJob& job :
             parseLine(text.substr(start, end - start), fmt::format("{}:{}", displayName, lineNumber), baseDir))
            jobs.push_back(std::move(job));
        start = end + 1;
    }
    if (jobs.empty()) throw BatchInputError(fmt::format("{}: expected at least one scene, found none", displayName));
    return jobs;
}

std::vector<BatchJob> readJobFile(const std::string& path) {
    std::error_code error;
    if (fs::is_directory(path, error)) throw IoError(path, "expected a job file, found a folder");
    if (!fs::exists(path, error)) throw BatchInputError(fmt::format("{}: no such job file", path));
    const std::string text = readInputDocument(path, kMaxJsonInputBytes, "the job file");
    registerRunInput(path);
    return parseJobList(text, path, fs::path(path).parent_path());
}

}  // namespace versor
