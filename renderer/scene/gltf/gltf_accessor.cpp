#include "renderer/scene/gltf/gltf_accessor.h"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

namespace versor {
namespace {

// An accessor without a buffer view allocates its zeros before any byte backs them: capped so
// that a count of 10^12 is an error, not an exhausted machine. The cap counts numbers, not
// elements, since each is a double: 2^24 of them, 128 MiB (a cap of 2^27 elements let a
// VEC3 take 3 GiB and a MAT4 16 GiB).
constexpr std::size_t kMaxUnbackedNumbers = std::size_t(1) << 24;

// The specification's bound on a buffer view's byteStride.
constexpr std::size_t kMaxByteStride = 252;

std::string_view typeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "an unknown type";
    }
}

std::string componentName(int componentType, bool normalized) {
    std::string_view name;
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: name = "BYTE"; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: name = "UNSIGNED_BYTE"; break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: name = "SHORT"; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: name = "UNSIGNED_SHORT"; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: name = "UNSIGNED_INT"; break;
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        default: return fmt::format("component type {}", componentType);
    }
    return fmt::format("{}{}", normalized ? "normalized " : "", name);
}

std::string allowedList(const AccessorUse& use) {
    std::string list;
    for (const int componentType : use.componentTypes) {
        if (!list.empty()) list += " or ";
        list += componentName(componentType, componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && use.normalizedIntegers);
    }
    return list;
}

// One component at `bytes` as the specification reads it.
double decode(const unsigned char* bytes, int componentType, bool normalized) {
    auto load = [&]<typename T>(T) {
        T value;
        std::memcpy(&value, bytes, sizeof value);
        return value;
    };
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double c = load(std::int8_t{});
            return normalized ? std::max(c / 127.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double c = load(std::uint8_t{});
            return normalized ? c / 255.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double c = load(std::int16_t{});
            return normalized ? std::max(c / 32767.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double c = load(std::uint16_t{});
            return normalized ? c / 65535.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return double(load(std::uint32_t{}));
        default: return double(load(float{}));
    }
}

// Buffer view `viewIndex`, named at `viewPointer` when there is no such view.
const tinygltf::BufferView& viewAt(const GltfFile& file, int viewIndex, std::string_view viewPointer) {
    const tinygltf::Model& model = file.model();
    if (viewIndex < 0 || std::size_t(viewIndex) >= model.bufferViews.size())
        throw file.error(viewPointer, fmt::format("expected the index of one of the file's {} buffer views, found {}",
                                                  model.bufferViews.size(), viewIndex));
    return model.bufferViews[std::size_t(viewIndex)];
}

// The bytes of buffer view `viewIndex` that `count` elements of `elementBytes` at `byteOffset`
// with `stride` read, checked against the view and the view against its buffer.
const unsigned char* checkedRange(const GltfFile& file, int viewIndex, std::string_view viewPointer,
                                  std::uint64_t byteOffset, std::uint64_t count, std::uint64_t elementBytes,
                                  std::uint64_t stride, std::string_view owner) {
    const tinygltf::Model& model = file.model();
    const tinygltf::BufferView& view = viewAt(file, viewIndex, viewPointer);
    const std::string viewPath = fmt::format("/bufferViews/{}", viewIndex);
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        throw file.error(viewPath + "/buffer",
                         fmt::format("expected the index of one of the file's {} buffers, found {}",
                                     model.buffers.size(), view.buffer));
    const std::uint64_t bufferBytes = model.buffers[std::size_t(view.buffer)].data.size();
    if (view.byteOffset > bufferBytes || view.byteLength > bufferBytes - view.byteOffset)
        throw file.error(viewPath, fmt::format("the view's bytes {} to {} run past the end of buffer {}, which has {} "
                                               "bytes",
                                               view.byteOffset, std::uint64_t(view.byteOffset) + view.byteLength,
                                               view.buffer, bufferBytes));
    if (count == 0) return nullptr;
    // The last element ends at byteOffset + (count - 1) * stride + elementBytes. With the offset
    // inside the view (below 2^32 in any file we read), count below 2^32 and stride and element
    // at most 256 bytes, the sum cannot overflow 64 bits.
    const bool tooFar = byteOffset > view.byteLength || count > (std::uint64_t(1) << 32);
    const std::uint64_t end = tooFar ? UINT64_MAX : byteOffset + (count - 1) * stride + elementBytes;
    if (end > view.byteLength)
        throw file.error(owner, fmt::format("its {} elements of {} bytes{} from byte {} run past the end of buffer "
                                            "view {}, which has {} bytes",
                                            count, elementBytes,
                                            stride != elementBytes ? fmt::format(" every {} bytes", stride) : "",
                                            byteOffset, viewIndex, view.byteLength));
    return model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + byteOffset;
}

void applySparse(const GltfFile& file, const tinygltf::Accessor& accessor, const std::string& pointer, int components,
                 std::size_t componentBytes, AccessorValues& result) {
    const auto& sparse = accessor.sparse;
    const std::string sparsePath = pointer + "/sparse";
    if (sparse.count < 1 || std::size_t(sparse.count) > result.count())
        throw file.error(
            sparsePath + "/count",
            fmt::format("expected between 1 and the accessor's {} elements, found {}", result.count(), sparse.count));
    const int indexType = sparse.indices.componentType;
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        throw file.error(sparsePath + "/indices/componentType",
                         fmt::format("expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT indices, found {}",
                                     componentName(indexType, false)));
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
        throw file.error(sparsePath, "expected byte offsets of 0 or more");
    const std::size_t indexBytes = std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(indexType)));
    const std::size_t elementBytes = componentBytes * std::size_t(components);
    const unsigned char* indices = checkedRange(file, sparse.indices.bufferView, sparsePath + "/indices/bufferView",
                                                std::uint64_t(sparse.indices.byteOffset), std::uint64_t(sparse.count),
                                                indexBytes, indexBytes, sparsePath + "/indices");
    const unsigned char* values = checkedRange(file, sparse.values.bufferView, sparsePath + "/values/bufferView",
                                               std::uint64_t(sparse.values.byteOffset), std::uint64_t(sparse.count),
                                               elementBytes, elementBytes, sparsePath + "/values");
    double previous = -1;
    for (std::size_t i = 0; i < std::size_t(sparse.count); ++i) {
        const double target = decode(indices + i * indexBytes, indexType, false);
        if (target <= previous || target >= double(result.count()))
            throw file.error(sparsePath + "/indices",
                             fmt::format("sparse index {} is {}: expected indices that strictly increase and stay "
                                         "below the accessor's count {}",
                                         i, target, result.count()));
        previous = target;
        for (int c = 0; c < components; ++c)
            result.values[std::size_t(target) * std::size_t(components) + std::size_t(c)] =
                decode(values + i * elementBytes + std::size_t(c) * componentBytes, accessor.componentType,
                       accessor.normalized);
    }
}

}  // namespace

AccessorValues readAccessor(const GltfFile& file, int index, std::string_view referrer, const AccessorUse& use) {
    const tinygltf::Model& model = file.model();
    if (index < 0 || std::size_t(index) >= model.accessors.size())
        throw file.error(referrer, fmt::format("expected the index of one of the file's {} accessors for {}, found {}",
                                               model.accessors.size(), use.what, index));
    const tinygltf::Accessor& accessor = model.accessors[std::size_t(index)];
    const std::string pointer = fmt::format("/accessors/{}", index);
    const bool integer = accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool allowed = std::find(use.componentTypes.begin(), use.componentTypes.end(), accessor.componentType) !=
                         use.componentTypes.end();
    if (accessor.type != use.type || !allowed || (integer && accessor.normalized != use.normalizedIntegers))
        throw file.error(pointer, fmt::format("{} needs a {} accessor of {}, found a {} accessor of {}", use.what,
                                              typeName(use.type), allowedList(use), typeName(accessor.type),
                                              componentName(accessor.componentType, accessor.normalized)));

    AccessorValues result;
    result.components = tinygltf::GetNumComponentsInType(std::uint32_t(accessor.type));
    const std::size_t componentBytes =
        std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(accessor.componentType)));
    const std::size_t elementBytes = componentBytes * std::size_t(result.components);
    if (accessor.bufferView < 0) {
        const std::size_t maxElements = kMaxUnbackedNumbers / std::size_t(result.components);
        if (accessor.count > maxElements)
            throw file.error(pointer + "/count",
                             fmt::format("an accessor without a buffer view may have at most {} "
                                         "{} elements ({} numbers), found {}",
                                         maxElements, typeName(accessor.type), kMaxUnbackedNumbers, accessor.count));
        result.values.assign(accessor.count * std::size_t(result.components), 0.0);
    } else {
        const tinygltf::BufferView& view = viewAt(file, accessor.bufferView, pointer + "/bufferView");
        const std::size_t stride = view.byteStride == 0 ? elementBytes : view.byteStride;
        if (stride < elementBytes || stride > kMaxByteStride)
            throw file.error(fmt::format("/bufferViews/{}/byteStride", accessor.bufferView),
                             fmt::format("expected a stride from accessor {}'s element size, {} bytes, to {}, found {}",
                                         index, elementBytes, kMaxByteStride, stride));
        const unsigned char* bytes = checkedRange(file, accessor.bufferView, pointer + "/bufferView",
                                                  accessor.byteOffset, accessor.count, elementBytes, stride, pointer);
        result.values.resize(accessor.count * std::size_t(result.components));
        for (std::size_t e = 0; e < accessor.count; ++e)
            for (int c = 0; c < result.components; ++c)
                result.values[e * std::size_t(result.components) + std::size_t(c)] = decode(
                    bytes + e * stride + std::size_t(c) * componentBytes, accessor.componentType, accessor.normalized);
    }
    if (accessor.sparse.isSparse) applySparse(file, accessor, pointer, result.components, componentBytes, result);
    return result;
}

}  // namespace versor
