// Which material each triangle of each instance is made of: for every instance, one material per
// material slot of its prototype mesh. Built once per sequence; the path tracer looks it up at
// every hit.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "renderer/geometry/hit.h"
#include "renderer/integrator/material.h"

namespace versor {

class SurfaceMaterials {
public:
    /// Appends the slots of the next instance (instances are added in InstanceId order). The
    /// materials must outlive this table.
    void addInstance(std::span<const Material* const> slotMaterials) {
        m_firstSlot.push_back(static_cast<std::uint32_t>(m_materials.size()));
        m_materials.insert(m_materials.end(), slotMaterials.begin(), slotMaterials.end());
    }

    /// The material of slot `slot` of `instance`; both in range.
    const Material& at(InstanceId instance, std::uint32_t slot) const {
        return *m_materials[m_firstSlot[static_cast<std::size_t>(instance)] + slot];
    }

    std::size_t instanceCount() const { return m_firstSlot.size(); }

private:
    std::vector<std::uint32_t> m_firstSlot;
    std::vector<const Material*> m_materials;
};

}  // namespace versor
