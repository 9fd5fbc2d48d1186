#include "renderer/integrator/dielectric_albedo.h"

#include <algorithm>
#include <cmath>

namespace versor {
namespace {

// kTable[side][k][j][i]: side, ior node k, roughness node j, cosine node i.
constexpr float kTable[2][kDielectricAlbedoIors][kDielectricAlbedoRoughnesses][kDielectricAlbedoCosines] = {
#include "renderer/integrator/dielectric_albedo_table.inc"
};

// The node below x in [0, 1] on n nodes and the fraction of the way to the next; NaN is 0.
struct Between {
    int index;
    float fraction;
};
Between between(float x, int n) {
    const float scaled = std::clamp(std::isnan(x) ? 0.0f : x, 0.0f, 1.0f) * float(n - 1);
    const int index = std::min(int(scaled), n - 2);
    return {index, scaled - float(index)};
}

float mix(float p, float q, float t) { return p + (q - p) * t; }

}  // namespace

double dielectricAlbedoIorOf(int k) {
    const double x = kDielectricAlbedoMaxX * double(k) / double(kDielectricAlbedoIors - 1);
    return (1.0 + x) / (1.0 - x);
}

float roughDielectricAlbedo(float cosTheta, float alpha, float eta) {
    const int side = eta > 1.0f ? 0 : 1;
    const float ior = side == 0 ? eta : 1.0f / eta;
    const Between c = between(cosTheta, kDielectricAlbedoCosines);
    const Between r = between(std::sqrt(alpha), kDielectricAlbedoRoughnesses);
    const Between x = between((ior - 1.0f) / (ior + 1.0f) / float(kDielectricAlbedoMaxX), kDielectricAlbedoIors);
    const auto atIor = [&](int k) {
        const float* low = kTable[side][k][r.index];
        const float* high = kTable[side][k][r.index + 1];
        return mix(mix(low[c.index], low[c.index + 1], c.fraction), mix(high[c.index], high[c.index + 1], c.fraction),
                   r.fraction);
    };
    return mix(atIor(x.index), atIor(x.index + 1), x.fraction);
}

}  // namespace versor
