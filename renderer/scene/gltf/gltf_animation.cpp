#include "renderer/scene/gltf/gltf_animation.h"

#include <cmath>

#include <fmt/format.h>

#include "renderer/scene/gltf/gltf_accessor.h"

namespace versor {
namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
// A key further than this from unit length is normalized with a warning (a float key is within
// about 1e-7), as a scene file's is.
constexpr double kUnitLengthTolerance = 1e-6;

enum class Interpolation { Linear, Step, CubicSpline };

struct SamplerKeys {
    std::vector<double> frames;
    AccessorValues values;  // one element per frame (a cubic spline's middle values)
    Interpolation interpolation = Interpolation::Linear;
    // CUBICSPLINE: each key's in and out tangents, per frame (glTF's are per second).
    AccessorValues inTangents, outTangents;
};

SamplerKeys readSampler(const GltfFile& file, std::size_t animation, int samplerIndex, const std::string& channelAt,
                        int outputType, std::initializer_list<int> outputComponents, double framesPerSecond,
                        double frameAtTimeZero) {
    const tinygltf::Animation& anim = file.model().animations[animation];
    if (samplerIndex < 0 || std::size_t(samplerIndex) >= anim.samplers.size())
        throw file.error(channelAt + "/sampler",
                         fmt::format("expected the index of one of the animation's {} samplers, "
                                     "found {}",
                                     anim.samplers.size(), samplerIndex));
    const tinygltf::AnimationSampler& sampler = anim.samplers[std::size_t(samplerIndex)];
    const std::string at = fmt::format("/animations/{}/samplers/{}", animation, samplerIndex);
    SamplerKeys keys;
    if (sampler.interpolation == "STEP") {
        keys.interpolation = Interpolation::Step;
    } else if (sampler.interpolation == "CUBICSPLINE") {
        keys.interpolation = Interpolation::CubicSpline;
    } else if (sampler.interpolation != "LINEAR") {
        throw file.error(at + "/interpolation", fmt::format("expected \"LINEAR\", \"STEP\" or \"CUBICSPLINE\", found "
                                                            "\"{}\"",
                                                            sampler.interpolation));
    }
    const AccessorValues times =
        readAccessor(file, sampler.input, at + "/input", {"the keyframe times", TINYGLTF_TYPE_SCALAR, {kFloat}});
    if (times.values.empty()) throw file.error(at + "/input", "expected at least one keyframe time");
    for (std::size_t i = 0; i < times.values.size(); ++i) {
        const double t = times.values[i];
        if (!std::isfinite(t) || (i > 0 && !(t > times.values[i - 1])))
            throw file.error(fmt::format("/accessors/{}", sampler.input),
                             fmt::format("keyframe time {} is {}: expected finite times that strictly increase", i, t));
        keys.frames.push_back(frameAtTimeZero + t * framesPerSecond);
    }
    const AccessorValues output =
        readAccessor(file, sampler.output, at + "/output", {"the keyframe values", outputType, outputComponents});
    const std::size_t perKey = keys.interpolation == Interpolation::CubicSpline ? 3 : 1;
    if (output.count() != times.count() * perKey)
        throw file.error(
            at + "/output",
            fmt::format("{} keyframe times need {} values{}, found {}", times.count(), times.count() * perKey,
                        perKey == 3 ? " (in-tangent, value, out-tangent each)" : "", output.count()));
    for (const double value : output.values)
        if (!std::isfinite(value))
            throw file.error(fmt::format("/accessors/{}", sampler.output),
                             fmt::format("a keyframe value is {}: expected finite numbers", value));
    // A cubic spline's output is (in-tangent, value, out-tangent) for each key.
    keys.values.components = keys.inTangents.components = keys.outTangents.components = output.components;
    for (std::size_t k = 0; k < times.count(); ++k)
        for (int c = 0; c < output.components; ++c) {
            keys.values.values.push_back(output.at(k * perKey + perKey / 2, c));
            if (perKey == 3) {
                keys.inTangents.values.push_back(output.at(3 * k, c) / framesPerSecond);
                keys.outTangents.values.push_back(output.at(3 * k + 2, c) / framesPerSecond);
            }
        }
    return keys;
}

VectorTrack vectorTrack(const SamplerKeys& keys) {
    const auto vec3 = [](const AccessorValues& values, std::size_t k) {
        return Vec3{values.at(k, 0), values.at(k, 1), values.at(k, 2)};
    };
    std::vector<VectorKey> vectorKeys;
    for (std::size_t k = 0; k < keys.frames.size(); ++k) vectorKeys.push_back({keys.frames[k], vec3(keys.values, k)});
    if (keys.interpolation == Interpolation::CubicSpline) {
        std::vector<VectorTangents> tangents;
        for (std::size_t k = 0; k < keys.frames.size(); ++k)
            tangents.push_back({vec3(keys.inTangents, k), vec3(keys.outTangents, k)});
        return VectorTrack(std::move(vectorKeys), std::move(tangents));
    }
    return VectorTrack(std::move(vectorKeys), keys.interpolation == Interpolation::Step ? VectorInterpolation::Step
                                                                                        : VectorInterpolation::Linear);
}

RotationTrack rotationTrack(const GltfFile& file, const SamplerKeys& keys, int outputAccessor) {
    std::vector<RotationKey> rotationKeys;
    for (std::size_t k = 0; k < keys.frames.size(); ++k) {
        // glTF writes [x, y, z, w], as Versor does.
        // glTF writes [x, y, z, w], as Versor does. Each key is normalized as a scene file's
        // keys are (transform_reading.cpp), so the same numbers give the same track.
        const Quaternion q{keys.values.at(k, 0), keys.values.at(k, 1), keys.values.at(k, 2), keys.values.at(k, 3)};
        const double len = length(q);
        if (len == 0.0)
            throw file.error(fmt::format("/accessors/{}", outputAccessor),
                             fmt::format("rotation key {} is a zero quaternion, which is no rotation", k));
        if (std::abs(len - 1.0) > kUnitLengthTolerance)
            file.warn(fmt::format("/accessors/{}", outputAccessor),
                      fmt::format("rotation key {} has length {:.6g}, not 1; normalized", k, len));
        rotationKeys.push_back({keys.frames[k], normalize(q), std::nullopt});
    }
    if (keys.interpolation == Interpolation::CubicSpline) {
        const auto quaternion = [](const AccessorValues& values, std::size_t k) {
            return Quaternion{values.at(k, 0), values.at(k, 1), values.at(k, 2), values.at(k, 3)};
        };
        std::vector<QuaternionTangents> tangents;
        for (std::size_t k = 0; k < keys.frames.size(); ++k)
            tangents.push_back({quaternion(keys.inTangents, k), quaternion(keys.outTangents, k)});
        return RotationTrack(std::move(rotationKeys), std::move(tangents));
    }
    return RotationTrack(std::move(rotationKeys), keys.interpolation == Interpolation::Step
                                                      ? RotationInterpolation::Step
                                                      : RotationInterpolation::Slerp);
}

}  // namespace

GltfAnimationTracks readGltfAnimations(const GltfFile& file, std::optional<std::size_t> only, double framesPerSecond,
                                       double frameAtTimeZero) {
    GltfAnimationTracks tracks;
    const tinygltf::Model& model = file.model();
    bool keyed = false;
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        if (only && *only != a) continue;
        const tinygltf::Animation& animation = model.animations[a];
        for (std::size_t c = 0; c < animation.channels.size(); ++c) {
            const tinygltf::AnimationChannel& channel = animation.channels[c];
            const std::string at = fmt::format("/animations/{}/channels/{}", a, c);
            if (channel.target_path == "weights") {
                file.warn(at + "/target/path", "morph target weights are not supported; the base mesh is rendered");
                continue;
            }
            if (channel.target_node < 0 && !channel.target_extensions.empty()) {
                file.warn(at + "/target", fmt::format("{} is not supported; the channel is ignored",
                                                      channel.target_extensions.begin()->first));
                continue;
            }
            if (channel.target_node < 0 || std::size_t(channel.target_node) >= model.nodes.size())
                throw file.error(at + "/target/node", fmt::format("expected the index of one of the file's {} nodes, "
                                                                  "found {}",
                                                                  model.nodes.size(), channel.target_node));
            GltfNodeTracks& node = tracks.nodes[std::size_t(channel.target_node)];
            const auto twice = [&] {
                return file.error(at, fmt::format("node {}'s {} is driven by two channels", channel.target_node,
                                                  channel.target_path));
            };
            SamplerKeys keys;
            if (channel.target_path == "rotation") {
                if (node.rotation) throw twice();
                keys = readSampler(file, a, channel.sampler, at, TINYGLTF_TYPE_VEC4,
                                   {kFloat, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                    TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                   framesPerSecond, frameAtTimeZero);
                node.rotation = rotationTrack(file, keys, animation.samplers[std::size_t(channel.sampler)].output);
            } else if (channel.target_path == "translation" || channel.target_path == "scale") {
                std::optional<VectorTrack>& part = channel.target_path == "scale" ? node.scale : node.translation;
                if (part) throw twice();
                keys = readSampler(file, a, channel.sampler, at, TINYGLTF_TYPE_VEC3, {kFloat}, framesPerSecond,
                                   frameAtTimeZero);
                part = vectorTrack(keys);
            } else {
                throw file.error(at + "/target/path", fmt::format("expected \"translation\", \"rotation\", \"scale\" "
                                                                  "or \"weights\", found \"{}\"",
                                                                  channel.target_path));
            }
            tracks.firstFrame = keyed ? std::min(tracks.firstFrame, keys.frames.front()) : keys.frames.front();
            tracks.lastFrame = keyed ? std::max(tracks.lastFrame, keys.frames.back()) : keys.frames.back();
            keyed = true;
        }
    }
    return tracks;
}

}  // namespace versor
