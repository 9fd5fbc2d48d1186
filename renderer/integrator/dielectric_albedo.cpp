#include "renderer/integrator/dielectric_albedo.h"

#include <algorithm>
#include <cmath>

#include "renderer/integrator/table_cell.h"

namespace versor {
namespace {

// kTable[side][k][j][i]: side, ior node k, roughness node j, cosine node i.
constexpr float kTable[2][kDielectricAlbedoIors][kDielectricAlbedoRoughnesses][kDielectricAlbedoCosines] = {
#include "renderer/integrator/dielectric_albedo_table.inc"
};

float mix(float p, float q, float t) { return p + (q - p) * t; }

}  // namespace

double dielectricAlbedoIorOf(int k) {
    const double x = kDielectricAlbedoMaxX * double(k) / double(kDielectricAlbedoIors - 1);
    return (1.0 + x) / (1.0 - x);
}

float roughDielectricAlbedo(float cosTheta, float alpha, float eta) {
    const int side = eta > 1.0f ? 0 : 1;
    const float ior = side == 0 ? eta : 1.0f / eta;
    const TableCell c = tableCell(cosTheta, kDielectricAlbedoCosines);
    const TableCell r = tableCell(std::sqrt(alpha), kDielectricAlbedoRoughnesses);
    const TableCell x = tableCell((ior - 1.0f) / (ior + 1.0f) / float(kDielectricAlbedoMaxX), kDielectricAlbedoIors);
    const auto atIor = [&](int k) {
        const float* low = kTable[side][k][r.index];
        const float* high = kTable[side][k][r.index + 1];
        return mix(mix(low[c.index], low[c.index + 1], c.fraction), mix(high[c.index], high[c.index + 1], c.fraction),
                   r.fraction);
    };
    return mix(atIor(x.index), atIor(x.index + 1), x.fraction);
}

}  // namespace versor
