// Reading a glTF accessor's elements out of its buffer view and buffer, with every bound the
// specification sets checked first: an accessor that reads past its view or its buffer, a stride
// shorter than an element, a sparse index out of order or out of range, is an error naming the
// accessor's JSON pointer, never a read out of bounds.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/scene/gltf/gltf_file.h"

namespace versor {

/// What a use of an accessor allows: its type (TINYGLTF_TYPE_VEC3, ...) and its component types
/// (TINYGLTF_COMPONENT_TYPE_FLOAT, ...) with whether integers must be `normalized` (true for
/// a colour or a texture coordinate stored as bytes, false for indices).
struct AccessorUse {
    /// Names the use in messages: "POSITION", "indices", "the keyframe times".
    std::string_view what;
    int type = 0;
    std::initializer_list<int> componentTypes;
    bool normalizedIntegers = true;
};

/// An accessor's elements: count() elements of components() numbers each, as doubles. Floats are
/// exact; normalized integers map to [0, 1] (unsigned) or [-1, 1] (signed, max(c / (2^(n-1) - 1),
/// -1)) as the specification says; other integers are their values.
struct AccessorValues {
    int components = 1;
    std::vector<double> values;

    std::size_t count() const { return values.size() / std::size_t(components); }
    double at(std::size_t element, int component) const {
        return values[element * std::size_t(components) + std::size_t(component)];
    }
};

/// The elements of accessor `index`, named at JSON pointer `referrer` (the value holding the
/// index) when it does not exist or does not fit `use`. A sparse accessor's substitutions are
/// applied; an accessor without a buffer view is zeros (plus its sparse values). Throws
/// SceneError.
AccessorValues readAccessor(const GltfFile& file, int index, std::string_view referrer, const AccessorUse& use);

}  // namespace versor
