// Helpers shared by the scene module's tests: catching the SceneError an action throws.
#pragma once

#include "renderer/scene/json_document.h"
#include "renderer/scene/scene_error.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace versor::test {

/// The SceneError `action` throws; records a test failure if it throws nothing.
template <typename Action>
SceneError sceneErrorOf(Action&& action) {
    try {
        std::forward<Action>(action)();
    } catch (const SceneError& error) {
        return error;
    }
    ADD_FAILURE() << "expected a SceneError, but nothing was thrown";
    return SceneError(Diagnostic{});
}

/// The SceneError parsing `text` (named "t.json") throws.
inline SceneError parseError(std::string text) {
    return sceneErrorOf([&] { JsonDocument::fromString(std::move(text), "t.json"); });
}

/// Path of a file in tests/data/scene/.
inline std::string dataPath(const std::string& name) {
    return std::string(VERSOR_SOURCE_DIR) + "/tests/data/scene/" + name;
}

}  // namespace versor::test
