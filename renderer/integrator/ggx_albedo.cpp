#include "renderer/integrator/ggx_albedo.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "renderer/integrator/table_cell.h"

namespace versor {
namespace {

// kTable[j][i]: roughness node j, cosine node i.
constexpr GgxAlbedo kTable[kGgxAlbedoRoughnesses][kGgxAlbedoCosines] = {
#include "renderer/integrator/ggx_albedo_table.inc"
};

// 2 integral of e(mu) mu dmu for e linear between the cosine nodes, in double: per segment
// [m0, m1] with values e0, e1, the integral of (e0 + (e1 - e0) (mu - m0) / h) 2 mu dmu.
constexpr double averageOfInterpolant(const GgxAlbedo (&row)[kGgxAlbedoCosines], float GgxAlbedo::*part) {
    constexpr double h = 1.0 / (kGgxAlbedoCosines - 1);
    double sum = 0.0;
    for (int i = 0; i + 1 < kGgxAlbedoCosines; ++i) {
        const double m0 = i * h, m1 = (i + 1) * h;
        const double e0 = row[i].*part, e1 = row[i + 1].*part;
        const double constant = e0 * (m1 * m1 - m0 * m0);
        const double slope = (e1 - e0) / h * ((2.0 / 3.0) * (m1 * m1 * m1 - m0 * m0 * m0) - m0 * (m1 * m1 - m0 * m0));
        sum += constant + slope;
    }
    return sum;
}

constexpr std::array<GgxAlbedo, kGgxAlbedoRoughnesses> makeAverages() {
    std::array<GgxAlbedo, kGgxAlbedoRoughnesses> averages{};
    for (int j = 0; j < kGgxAlbedoRoughnesses; ++j)
        averages[j] = {float(averageOfInterpolant(kTable[j], &GgxAlbedo::a)),
                       float(averageOfInterpolant(kTable[j], &GgxAlbedo::b))};
    return averages;
}

constexpr std::array<GgxAlbedo, kGgxAlbedoRoughnesses> kAverages = makeAverages();

GgxAlbedo mix(const GgxAlbedo& p, const GgxAlbedo& q, float t) {
    return {p.a + (q.a - p.a) * t, p.b + (q.b - p.b) * t};
}

}  // namespace

GgxAlbedo ggxAlbedo(float cosTheta, float roughness) {
    const TableCell r = tableCell(roughness, kGgxAlbedoRoughnesses), c = tableCell(cosTheta, kGgxAlbedoCosines);
    const GgxAlbedo* low = kTable[r.index];
    const GgxAlbedo* high = kTable[r.index + 1];
    return mix(mix(low[c.index], low[c.index + 1], c.fraction), mix(high[c.index], high[c.index + 1], c.fraction),
               r.fraction);
}

GgxAlbedo ggxAverageAlbedo(float roughness) {
    const TableCell r = tableCell(roughness, kGgxAlbedoRoughnesses);
    return mix(kAverages[r.index], kAverages[r.index + 1], r.fraction);
}

}  // namespace versor
