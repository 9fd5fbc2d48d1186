// Reading the "animation" section and the animated transforms of objects and the camera: the
// static form, the start/end form, keyframes and spins (scenes/README.md, "Animation").
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "renderer/animation/spin.h"
#include "renderer/core/error.h"
#include "renderer/integrator/camera.h"
#include "renderer/math/rotation_matrix.h"
#include "renderer/scene/scene_reading.h"

namespace versor {

namespace {

Vec3 readTranslation(const JsonNode& node) { return node.vec3("a translation [x, y, z] of 3 numbers"); }

RotationInterpolation readRotationInterpolation(const JsonNode& node) {
    return node.enumeration<RotationInterpolation>({{"slerp", RotationInterpolation::Slerp},
                                                    {"nlerp", RotationInterpolation::Nlerp},
                                                    {"squad", RotationInterpolation::Squad},
                                                    {"step", RotationInterpolation::Step},
                                                    {"euler", RotationInterpolation::Euler}});
}

VectorInterpolation readVectorInterpolation(const JsonNode& node) {
    return node.enumeration<VectorInterpolation>({{"linear", VectorInterpolation::Linear},
                                                  {"step", VectorInterpolation::Step},
                                                  {"smooth", VectorInterpolation::Smooth}});
}

// How each track of one transform interpolates: "interpolation" is either the rotation's method
// alone or {"rotation", "translation", "scale", "euler_order", "convention"}; "path" picks the arc.
struct TrackOptions {
    RotationInterpolation rotation = RotationInterpolation::Slerp;
    VectorInterpolation translation = VectorInterpolation::Linear;
    VectorInterpolation scale = VectorInterpolation::Linear;
    std::optional<EulerSequence> euler;
    RotationPath path = RotationPath::Shortest;
};

TrackOptions readTrackOptions(const JsonNode& owner) {
    TrackOptions options;
    if (const auto node = owner.optional("interpolation")) {
        if (node->isString()) {
            options.rotation = readRotationInterpolation(*node);
        } else {
            if (!node->isObject())
                throw node->expected(
                    "a rotation interpolation (\"slerp\", \"nlerp\", \"squad\", \"step\", \"euler\") or "
                    "{\"rotation\": ..., \"translation\": ..., \"scale\": ...}");
            node->allowKeys({"rotation", "translation", "scale", "euler_order", "convention"});
            if (const auto r = node->optional("rotation")) options.rotation = readRotationInterpolation(*r);
            if (const auto t = node->optional("translation")) options.translation = readVectorInterpolation(*t);
            if (const auto s = node->optional("scale")) options.scale = readVectorInterpolation(*s);
            if (node->has("euler_order") || node->has("convention")) {
                if (options.rotation != RotationInterpolation::Euler)
                    throw node->error("\"euler_order\" and \"convention\" apply only to \"rotation\": \"euler\"");
                EulerSequence sequence;
                if (const auto o = node->optional("euler_order")) sequence.order = readEulerOrder(*o);
                if (const auto c = node->optional("convention")) sequence.convention = readEulerConvention(*c);
                options.euler = sequence;
            }
        }
    }
    if (const auto path = owner.optional("path")) {
        options.path =
            path->enumeration<RotationPath>({{"shortest", RotationPath::Shortest}, {"long", RotationPath::Long}});
        if (options.path == RotationPath::Long && options.rotation != RotationInterpolation::Slerp)
            throw path->error(
                "\"path\": \"long\" needs slerp interpolation (the other methods have no long way round)");
    }
    return options;
}

// The Euler sequence an Euler track blends in: the one asked for, else that of the first key
// written as Euler angles, else XYZ extrinsic. Keys written in another sequence (or as
// quaternions) get their angles derived from the rotation, so they are dropped here.
RotationTrack makeRotationTrack(std::vector<RotationKey> keys, const std::vector<EulerSequence>& written,
                                const TrackOptions& options) {
    EulerSequence sequence = options.euler.value_or(EulerSequence{});
    if (!options.euler) {
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (keys[i].eulerRadians) {
                sequence = written[i];
                break;
            }
    }
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (keys[i].eulerRadians &&
            (written[i].order != sequence.order || written[i].convention != sequence.convention))
            keys[i].eulerRadians.reset();
    return RotationTrack(std::move(keys), options.rotation, options.path, sequence);
}

RotationKey rotationKey(double frame, const WrittenRotation& written) {
    return {frame, written.rotation, written.eulerRadians};
}

const AnimationSettings& requireAnimation(const SceneReading& reading, const JsonNode& node) {
    if (!reading.scene.animation.animated)
        throw node.error("an animated value needs an \"animation\" section giving the first and last frame");
    return reading.scene.animation;
}

// {"start": v, "end": v}: a two-key track over the whole frame range.
template <typename Read>
auto readStartEnd(const SceneReading& reading, const JsonNode& node, Read read) {
    node.allowKeys({"start", "end"});
    const AnimationSettings& animation = requireAnimation(reading, node);
    struct StartEnd {
        double startFrame, endFrame;
        decltype(read(node)) start, end;
    };
    return StartEnd{double(animation.firstFrame), double(animation.lastFrame), read(node.required("start")),
                    read(node.required("end"))};
}

// A fixed value, or {"start", "end"}.
VectorTrack readVectorValue(const SceneReading& reading, const JsonNode& node, VectorInterpolation interpolation,
                            Vec3 (*read)(const JsonNode&)) {
    if (!node.isObject()) return VectorTrack(read(node));
    const auto keys = readStartEnd(reading, node, read);
    if (keys.startFrame == keys.endFrame) return VectorTrack(keys.start);
    return VectorTrack({{keys.startFrame, keys.start}, {keys.endFrame, keys.end}}, interpolation);
}

Vec3 readAnimatedScale(const JsonNode& node) { return readScale(node, true); }
Vec3 readStaticScale(const JsonNode& node) { return readScale(node, false); }

// Frames must increase from key to key; each key's own place in the file is named.
double readKeyFrame(const JsonNode& key, std::optional<double> previous) {
    const JsonNode frameNode = key.required("frame");
    const double frame = frameNode.number();
    if (previous && !(frame > *previous))
        throw frameNode.error(
            fmt::format("key frames must increase: this key is at frame {}, the one before at {}", frame, *previous));
    return frame;
}

// Collects one component's keys from the keys that give it.
struct KeyLists {
    std::vector<VectorKey> translation;
    std::vector<RotationKey> rotation;
    std::vector<EulerSequence> rotationSequence;
    std::vector<VectorKey> scale;
};

AnimatedTransform tracksFromKeys(const KeyLists& keys, const TrackOptions& options, const JsonNode& keyframes,
                                 const TrsTransform& base) {
    AnimatedTransform transform = AnimatedTransform::constant(base);
    if (!keys.translation.empty()) transform.translation = VectorTrack(keys.translation, options.translation);
    if (!keys.rotation.empty()) transform.rotation = makeRotationTrack(keys.rotation, keys.rotationSequence, options);
    if (!keys.scale.empty()) transform.scale = VectorTrack(keys.scale, options.scale);
    if (keys.translation.empty() && keys.rotation.empty() && keys.scale.empty())
        throw keyframes.error("no key gives a \"translation\", \"rotation\" or \"scale\"");
    return transform;
}

// Keyframes, with any part that no key gives allowed beside them as a fixed value.
AnimatedTransform readObjectKeyframes(const JsonNode& object) {
    for (const char* key : {"orientation", "spin"})
        if (object.has(key))
            throw object.required(key).keyError(fmt::format("\"{}\" cannot be combined with \"keyframes\"", key));
    const JsonNode keyframes = object.required("keyframes");
    if (!keyframes.isArray() || keyframes.size() == 0)
        throw keyframes.expected("a list of keys such as [{\"frame\": 1, \"rotation\": [0, 0, 0, 1]}, ...]");
    const TrackOptions options = readTrackOptions(object);
    KeyLists keys;
    std::optional<double> previous;
    for (const JsonNode key : keyframes.elements()) {
        if (!key.isObject())
            throw key.expected("a key {\"frame\": f, \"rotation\": ..., \"translation\": ..., \"scale\": ...}");
        key.allowKeys({"frame", "translation", "rotation", "scale"});
        const double frame = readKeyFrame(key, previous);
        previous = frame;
        if (const auto t = key.optional("translation")) keys.translation.push_back({frame, readTranslation(*t)});
        if (const auto r = key.optional("rotation")) {
            const WrittenRotation written = readWrittenRotation(*r);
            keys.rotation.push_back(rotationKey(frame, written));
            keys.rotationSequence.push_back(written.eulerSequence);
        }
        if (const auto s = key.optional("scale")) keys.scale.push_back({frame, readAnimatedScale(*s)});
    }
    TrsTransform fixed;
    const auto fixedPart = [&](const char* name, bool keyed) -> std::optional<JsonNode> {
        const auto node = object.optional(name);
        if (node && keyed)
            throw node->keyError(
                fmt::format("\"{}\" is given in the keys too: give it fixed here or in the keys, not both", name));
        return node;
    };
    if (const auto t = fixedPart("translation", !keys.translation.empty())) fixed.translation = readTranslation(*t);
    if (const auto r = fixedPart("rotation", !keys.rotation.empty())) fixed.rotation = readRotation(*r);
    if (const auto s = fixedPart("scale", !keys.scale.empty())) fixed.scale = readStaticScale(*s);
    return tracksFromKeys(keys, options, keyframes, fixed);
}

RotationTrack readSpin(const SceneReading& reading, const JsonNode& node, const Quaternion& base) {
    node.allowKeys({"axis", "turns", "degrees", "start_frame", "end_frame", "loop"});
    const AnimationSettings& animation = requireAnimation(reading, node);
    Spin spin;
    if (const auto axis = node.optional("axis")) {
        spin.axis = axis->vec3("an axis [x, y, z] of 3 numbers");
        if (length(spin.axis) == 0.0) throw axis->error("a spin axis must not be the zero vector");
    }
    if (node.has("turns") == node.has("degrees"))
        throw node.error("a spin needs exactly one of \"turns\" and \"degrees\"");
    const JsonNode amount = node.required(node.has("turns") ? "turns" : "degrees");
    spin.degrees = node.has("turns") ? 360.0 * amount.number() : amount.number();
    if (std::abs(spin.degrees) > kMaxSpinDegrees)
        throw amount.error(
            fmt::format("a spin of at most {:.0f} degrees ({:g} turns) either way is allowed, found {:.0f} degrees",
                        kMaxSpinDegrees, kMaxSpinDegrees / 360.0, spin.degrees));
    spin.startFrame = node.has("start_frame") ? node.required("start_frame").number() : animation.firstFrame;
    spin.endFrame = node.has("end_frame") ? node.required("end_frame").number() : animation.lastFrame;
    if (const auto loop = node.optional("loop")) spin.loop = loop->boolean();
    if (spin.endFrame < spin.startFrame || (!spin.loop && spin.endFrame == spin.startFrame))
        throw node.error(fmt::format("a spin's \"end_frame\" ({}) must come after its \"start_frame\" ({}){}",
                                     spin.endFrame, spin.startFrame, spin.loop ? " or equal it" : ""));
    try {
        return RotationTrack(spinKeys(spin, base), RotationInterpolation::Slerp);
    } catch (const std::invalid_argument& e) {
        // What the checks above leave to spinKeys: a spin so fast over so few frames that two
        // of its keys fall on the same frame.
        std::string reason = e.what();
        if (reason.starts_with("spinKeys: ")) reason.erase(0, 10);
        throw node.error(reason);
    }
}

}  // namespace

AnimationSettings readAnimation(const JsonNode& node) {
    node.allowKeys({"first_frame", "last_frame", "fps", "shutter"});
    AnimationSettings animation;
    animation.animated = true;
    animation.firstFrame = node.required("first_frame").integer<std::int32_t>(-1000000000, 1000000000);
    const JsonNode last = node.required("last_frame");
    animation.lastFrame = last.integer<std::int32_t>(-1000000000, 1000000000);
    if (animation.lastFrame < animation.firstFrame)
        throw last.error(
            fmt::format("the last frame ({}) comes before the first ({})", animation.lastFrame, animation.firstFrame));
    const std::int64_t frameCount = std::int64_t(animation.lastFrame) - animation.firstFrame + 1;
    if (frameCount > kMaxAnimationFrames)
        throw last.error(fmt::format("an animation may have at most {} frames, found {} (frames {} to {})",
                                     kMaxAnimationFrames, frameCount, animation.firstFrame, animation.lastFrame));
    if (const auto fps = node.optional("fps")) animation.framesPerSecond = fps->positiveNumber();
    if (const auto shutter = node.optional("shutter")) {
        if (shutter->isNumber()) {
            // A shutter of s frames centred on the frame, as Cycles' default "center on frame".
            const double s = shutter->number(0.0, 1.0);
            animation.shutter = {-s / 2, s / 2};
        } else {
            shutter->allowKeys({"open", "close"});
            animation.shutter.open = shutter->required("open").number(-1.0, 1.0);
            const JsonNode close = shutter->required("close");
            animation.shutter.close = close.number(-1.0, 1.0);
            if (animation.shutter.close < animation.shutter.open)
                throw close.error("the shutter closes before it opens");
        }
    }
    return animation;
}

namespace {

// The object-space point rotation and scale turn about: fixed, since Embree's motion blur
// interpolates T * R * S with one shift (see toEmbreeDecomposition), and a moving pivot is a
// translation track in disguise.
Vec3 readPivot(const JsonNode& object) {
    const auto pivot = object.optional("pivot");
    if (!pivot) return {0, 0, 0};
    if (pivot->isObject())
        throw pivot->expected("a fixed pivot [x, y, z] (a pivot is not animated; animate \"translation\" instead)");
    return pivot->vec3("a pivot [x, y, z] of 3 numbers, in object space");
}

AnimatedTransform readTransformTracks(const SceneReading& reading, const JsonNode& object) {
    if (object.has("keyframes")) return readObjectKeyframes(object);
    if (object.has("orientation") && object.has("rotation"))
        throw object.required("orientation")
            .keyError("give \"rotation\" (fixed) or \"orientation\" (start/end), not both");
    if (object.has("orientation") && object.has("spin"))
        throw object.required("spin").keyError(
            "\"spin\" turns the fixed \"rotation\"; it cannot be combined with \"orientation\"");
    const TrackOptions options = readTrackOptions(object);
    AnimatedTransform transform;
    if (const auto t = object.optional("translation"))
        transform.translation = readVectorValue(reading, *t, options.translation, readTranslation);
    if (const auto s = object.optional("scale"))
        transform.scale =
            readVectorValue(reading, *s, options.scale, s->isObject() ? readAnimatedScale : readStaticScale);
    Quaternion base = Quaternion::identity();
    if (const auto r = object.optional("rotation")) {
        base = readRotation(*r);
        transform.rotation = RotationTrack(base);
    }
    if (const auto o = object.optional("orientation")) {
        if (!o->isObject())
            throw o->expected("{\"start\": rotation, \"end\": rotation} (a fixed rotation is \"rotation\")");
        const auto keys = readStartEnd(reading, *o, readWrittenRotation);
        if (keys.startFrame == keys.endFrame) {
            transform.rotation = RotationTrack(keys.start.rotation);
        } else {
            transform.rotation =
                makeRotationTrack({rotationKey(keys.startFrame, keys.start), rotationKey(keys.endFrame, keys.end)},
                                  {keys.start.eulerSequence, keys.end.eulerSequence}, options);
        }
    } else if (object.has("interpolation") || object.has("path")) {
        if (!object.has("spin") || object.has("path"))
            throw object.required(object.has("path") ? "path" : "interpolation")
                .keyError("\"interpolation\" and \"path\" apply to \"orientation\" or \"keyframes\"");
    }
    if (const auto spin = object.optional("spin")) transform.rotation = readSpin(reading, *spin, base);
    return transform;
}

}  // namespace

AnimatedTransform readObjectTransform(const SceneReading& reading, const JsonNode& object) {
    AnimatedTransform transform = readTransformTracks(reading, object);
    transform.pivot = readPivot(object);
    return transform;
}

namespace {

// A camera key's rotation: "rotation", or "look_at" (with "up") from the key's position.
std::optional<Quaternion> readCameraAim(const JsonNode& node, const Vec3& position) {
    if (const auto lookAt = node.optional("look_at")) {
        if (node.has("rotation"))
            throw node.required("rotation").keyError("give \"look_at\" or \"rotation\", not both");
        const Vec3 target = lookAt->vec3();
        const Vec3 up = node.has("up") ? node.required("up").vec3() : Vec3{0, 1, 0};
        try {
            return quaternionFromMatrix(Camera::lookAt(position, target, up).linear());
        } catch (const Error& e) {
            throw lookAt->error(e.what());
        }
    }
    if (node.has("up")) throw node.required("up").keyError("\"up\" only applies with \"look_at\"");
    if (const auto rotation = node.optional("rotation")) return readRotation(*rotation);
    return std::nullopt;
}

AnimatedTransform readCameraKeyframes(const JsonNode& camera, std::optional<double>& lookDistance) {
    for (const char* key : {"position", "look_at", "up", "rotation", "orientation"})
        if (camera.has(key))
            throw camera.required(key).keyError(
                fmt::format("\"{}\" cannot be combined with \"keyframes\": give it in the keys", key));
    const JsonNode keyframes = camera.required("keyframes");
    if (!keyframes.isArray() || keyframes.size() == 0)
        throw keyframes.expected(
            "a list of keys such as [{\"frame\": 1, \"position\": [0, 1, 4], \"look_at\": [0, 1, 0]}, ...]");
    const TrackOptions options = readTrackOptions(camera);
    KeyLists keys;
    std::optional<double> previous;
    Vec3 position{0, 0, 0};
    for (const JsonNode key : keyframes.elements()) {
        if (!key.isObject())
            throw key.expected("a key {\"frame\": f, \"position\": ..., \"look_at\": ... or \"rotation\": ...}");
        key.allowKeys({"frame", "position", "look_at", "up", "rotation"});
        const double frame = readKeyFrame(key, previous);
        previous = frame;
        // A key without a position aims from where the camera is at that frame so far: the last
        // key's position (positions between keys are not known until the track is built).
        if (const auto p = key.optional("position")) {
            position = p->vec3();
            keys.translation.push_back({frame, position});
        }
        if (const auto aim = readCameraAim(key, position)) {
            keys.rotation.push_back({frame, *aim, std::nullopt});
            keys.rotationSequence.push_back({});
            if (!lookDistance && key.has("look_at")) lookDistance = length(key.required("look_at").vec3() - position);
        }
    }
    return tracksFromKeys(keys, options, keyframes, TrsTransform{});
}

}  // namespace

AnimatedTransform readCameraTransform(const SceneReading& reading, const JsonNode& camera,
                                      std::optional<double>& lookDistance) {
    if (camera.has("keyframes")) return readCameraKeyframes(camera, lookDistance);
    const TrackOptions options = readTrackOptions(camera);
    AnimatedTransform transform;
    Vec3 start{0, 0, 0}, end{0, 0, 0};
    std::optional<double> startFrame, endFrame;
    if (const auto p = camera.optional("position")) {
        if (p->isObject()) {
            const auto keys = readStartEnd(reading, *p, [](const JsonNode& n) { return n.vec3(); });
            start = keys.start;
            end = keys.end;
            startFrame = keys.startFrame;
            endFrame = keys.endFrame;
            if (*startFrame != *endFrame)
                transform.translation = VectorTrack({{*startFrame, start}, {*endFrame, end}}, options.translation);
            else
                transform.translation = VectorTrack(start);
        } else {
            start = end = p->vec3();
            transform.translation = VectorTrack(start);
        }
    }
    if (const auto o = camera.optional("orientation")) {
        for (const char* key : {"look_at", "rotation"})
            if (camera.has(key))
                throw camera.required(key).keyError(fmt::format("give \"orientation\" or \"{}\", not both", key));
        if (!o->isObject())
            throw o->expected("{\"start\": rotation, \"end\": rotation} (a fixed rotation is \"rotation\")");
        const auto keys = readStartEnd(reading, *o, readWrittenRotation);
        transform.rotation =
            keys.startFrame == keys.endFrame
                ? RotationTrack(keys.start.rotation)
                : makeRotationTrack({rotationKey(keys.startFrame, keys.start), rotationKey(keys.endFrame, keys.end)},
                                    {keys.start.eulerSequence, keys.end.eulerSequence}, options);
        return transform;
    }
    const std::optional<Quaternion> aimStart = readCameraAim(camera, start);
    if (!aimStart) return transform;
    if (camera.has("look_at")) lookDistance = length(camera.required("look_at").vec3() - start);
    // A moving camera that looks at a fixed point: aimed at it from both ends, slerped between.
    if (startFrame && *startFrame != *endFrame && camera.has("look_at")) {
        const Quaternion aimEnd = *readCameraAim(camera, end);
        transform.rotation = RotationTrack({{*startFrame, *aimStart, std::nullopt}, {*endFrame, aimEnd, std::nullopt}},
                                           options.rotation, options.path);
    } else {
        transform.rotation = RotationTrack(*aimStart);
    }
    return transform;
}

}  // namespace versor
