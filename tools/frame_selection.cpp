#include "tools/frame_selection.h"

#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/core/usage_error.h"
#include "renderer/sequence/frame_list.h"

namespace versor::tools {

void FrameSelection::attach(CLI::App& command, const std::string& verb) {
    CLI::Option* list = command.add_option("--frames", frames,
                                           fmt::format("Frames to {}, e.g. 1-240x2,300 (ranges, steps, lists)", verb));
    CLI::Option* one = command.add_option("--frame", frame, fmt::format("One frame to {}", verb));
    list->excludes(one);
}

std::vector<std::int32_t> FrameSelection::resolve(const Scene& scene) const {
    if (!frames && !frame) return {};
    const std::string option = frames ? "--frames" : "--frame";
    const std::string text = frames ? *frames : std::to_string(*frame);
    std::vector<std::int32_t> chosen;
    try {
        chosen = frames ? parseFrameList(*frames, option) : std::vector<std::int32_t>{*frame};
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
    if (!scene.animation.animated)
        throw UsageError(fmt::format("{} {}: {} has no \"animation\" section, so it has one frame only", option, text,
                                     scene.sourcePath));
    try {
        checkFramesInRange(chosen, scene.animation.firstFrame, scene.animation.lastFrame, text, option);
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
    return chosen;
}

}  // namespace versor::tools
