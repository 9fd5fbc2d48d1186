// The eight-lane kernel. Written with GCC's vector extensions (so it reads like the scalar code
// it mirrors) plus AVX2 intrinsics where they have no spelling (square roots, gathers, lane
// permutations, byte shuffles). Every function is marked for AVX2 on its own: a `#pragma GCC
// target` would also compile the inline functions of the headers included here for AVX2, and
// the linker could then pick those copies for callers that run on processors without it.
//
// Bit-identity with PathTracer::shade rests on three things: the same IEEE operations in the
// same order (no fused multiply-add: the project compiles with -ffp-contract=off), the same
// comparisons (std::min(a, b) is b < a ? b : a, NaN cases included), and the same integer
// hashing for the sampler (renderer/sampling/pixel_sampler.h).
#include "renderer/integrator/wide_diffuse_shading.h"

#include <cstring>
#include <limits>
#include <numbers>

#include <immintrin.h>

#include "renderer/geometry/ray_offset.h"
#include "renderer/integrator/sampler_slots.h"
#include "renderer/sampling/pixel_sampler.h"

// The helpers pass 256- and 512-bit vectors by value; they are always inlined, so the ABI
// warnings about such arguments without AVX enabled do not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace versor {

namespace {

using vf = float __attribute__((vector_size(32)));
using vi = std::int32_t __attribute__((vector_size(32)));
using vu = std::uint32_t __attribute__((vector_size(32)));
// Eight 64-bit lanes (two AVX2 registers, which GCC splits the operations over).
using vq8 = std::uint64_t __attribute__((vector_size(64)));
using vd8 = double __attribute__((vector_size(64)));

#define VERSOR_AVX2 __attribute__((target("avx2"), always_inline)) inline

struct V3 {
    vf x, y, z;
};

VERSOR_AVX2 vf dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
VERSOR_AVX2 V3 negated(const V3& a) { return {-a.x, -a.y, -a.z}; }
VERSOR_AVX2 V3 select(vi mask, const V3& a, const V3& b) {
    return {mask ? a.x : b.x, mask ? a.y : b.y, mask ? a.z : b.z};
}
VERSOR_AVX2 vf squareRoot(vf x) { return (vf)_mm256_sqrt_ps((__m256)x); }
VERSOR_AVX2 vf absolute(vf x) { return (vf)((vu)x & 0x7fffffffu); }
VERSOR_AVX2 vf broadcast(float f) { return vf{} + f; }
// std::min and std::max, including which operand a NaN gives.
VERSOR_AVX2 vf minimum(vf a, vf b) { return b < a ? b : a; }
VERSOR_AVX2 vf maximum(vf a, vf b) { return a < b ? b : a; }
VERSOR_AVX2 vf load(const float* p) {
    vf v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
VERSOR_AVX2 void store(float* p, vf v) { std::memcpy(p, &v, sizeof v); }
VERSOR_AVX2 void store(std::int32_t* p, vi v) { std::memcpy(p, &v, sizeof v); }
VERSOR_AVX2 vf gather(const float* base, vi index) { return (vf)_mm256_i32gather_ps(base, (__m256i)index, 4); }
// The masked gathers, with every lane on: GCC 12 warns that the unmasked double gather reads
// its undefined source register.
VERSOR_AVX2 vd8 gather(const double* base, vi index) {
    const __m256i i = (__m256i)index;
    const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    const __m256d low = _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, _mm256_castsi256_si128(i), all, 8);
    const __m256d high = _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, _mm256_extracti128_si256(i, 1), all, 8);
    vd8 r;
    std::memcpy(&r, &low, 32);
    std::memcpy(reinterpret_cast<char*>(&r) + 32, &high, 32);
    return r;
}

// ---- The sampler (PixelSampler, hash.h, sobol.h), lane by lane. The eight points are at the
// same depth of paths of the same pixel, so each slot's hash of (pixel, slot) is one scalar
// computation; only the sample indices differ between lanes.

// Bit reversal of each lane: the bytes reversed by a shuffle, each byte's nibbles reversed
// and swapped by two 16-entry table lookups (PSHUFB).
VERSOR_AVX2 vu reverseBits32(vu x) {
    // Byte tables in 32-bit words (little-endian), the same in both 128-bit halves.
    const auto table = [](unsigned a, unsigned b, unsigned c, unsigned d) __attribute__((target("avx2"))) {
        return _mm256_setr_epi32(int(a), int(b), int(c), int(d), int(a), int(b), int(c), int(d));
    };
    const __m256i byteSwap = table(0x00010203u, 0x04050607u, 0x08090a0bu, 0x0c0d0e0fu);
    // rev4(n) << 4 and rev4(n) for each nibble n.
    const __m256i reversedHigh = table(0xc0408000u, 0xe060a020u, 0xd0509010u, 0xf070b030u);
    const __m256i reversedLow = table(0x0c040800u, 0x0e060a02u, 0x0d050901u, 0x0f070b03u);
    const __m256i swapped = _mm256_shuffle_epi8((__m256i)x, byteSwap);
    const __m256i nibbles = _mm256_set1_epi8(0x0f);
    const __m256i low = _mm256_and_si256(swapped, nibbles);
    const __m256i high = _mm256_and_si256(_mm256_srli_epi32(swapped, 4), nibbles);
    return (vu)_mm256_or_si256(_mm256_shuffle_epi8(reversedHigh, low), _mm256_shuffle_epi8(reversedLow, high));
}
// hash.h's owenScrambleReversed, step for step, on eight values with one seed. A copy, not a
// shared template: the scalar one must stay a plain constexpr function for the scalar code, and
// wide_diffuse_shading_test's bit-for-bit comparison fails if the two ever differ.
VERSOR_AVX2 vu owenScrambleReversed(vu x, std::uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}
// sobol1Reversed(index) without its tables: by Lucas' theorem the Pascal matrix mod 2 has a 1
// in row j, column k exactly where the bits of j are a subset of those of k, so bit j of the
// reversed coordinate is the XOR of the index bits k that are supersets of j: a superset-sum
// transform over the five bits of a bit position, one shift, mask and XOR per bit.
VERSOR_AVX2 vu sobol1Reversed(vu index) {
    index ^= (index >> 1) & 0x55555555u;
    index ^= (index >> 2) & 0x33333333u;
    index ^= (index >> 4) & 0x0f0f0f0fu;
    index ^= (index >> 8) & 0x00ff00ffu;
    index ^= (index >> 16) & 0x0000ffffu;
    return index;
}
VERSOR_AVX2 vf fixedToUnitFloat(vu bits) { return __builtin_convertvector((vi)(bits >> 8), vf) * 0x1p-24f; }

struct Slot {
    vu index, sobolY;
    std::uint32_t seedX, seedY;
};
// PixelSampler::nextSlot for slot `slot` of eight samples of one pixel.
VERSOR_AVX2 Slot slotAt(std::uint64_t pixelKey, vu reversedIndex, std::uint32_t slot) {
    const PixelSampler::SlotSeeds seeds = PixelSampler::slotSeeds(pixelKey, slot);
    const vu index = reverseBits32(owenScrambleReversed(reversedIndex, seeds.shuffle));
    return {index, sobol1Reversed(index), seeds.x, seeds.y};
}
VERSOR_AVX2 void sample2D(std::uint64_t pixelKey, vu reversedIndex, std::uint32_t slot, vf& u0, vf& u1) {
    const Slot s = slotAt(pixelKey, reversedIndex, slot);
    u0 = fixedToUnitFloat(reverseBits32(owenScrambleReversed(s.index, s.seedX)));
    u1 = fixedToUnitFloat(reverseBits32(owenScrambleReversed(s.sobolY, s.seedY)));
}
VERSOR_AVX2 vf sample1D(std::uint64_t pixelKey, vu reversedIndex, std::uint32_t slot) {
    const Slot s = slotAt(pixelKey, reversedIndex, slot);
    return fixedToUnitFloat(reverseBits32(owenScrambleReversed(s.index, s.seedX)));
}

// ---- Geometry (ray_offset.h, frame.h).

VERSOR_AVX2 vf offsetCoordinate(vf p, vf n, vf scale) {
    const vi ulps = __builtin_convertvector(256.0f * n, vi);
    const vi bits = (vi)p + (p < 0.0f ? -ulps : ulps);
    return absolute(p) < scale * (1.0f / 32.0f) ? p + (scale * (1.0f / 65536.0f)) * n : (vf)bits;
}
VERSOR_AVX2 V3 offsetRayOrigin(const V3& p, const V3& ng, const V3& direction, vf scale) {
    const V3 n = select(dot(direction, ng) < 0.0f, negated(ng), ng);
    return {offsetCoordinate(p.x, n.x, scale), offsetCoordinate(p.y, n.y, scale), offsetCoordinate(p.z, n.z, scale)};
}

struct Frame {
    V3 tangent, bitangent, normal;
    VERSOR_AVX2 V3 toLocal(const V3& v) const { return {dot(v, tangent), dot(v, bitangent), dot(v, normal)}; }
};
VERSOR_AVX2 Frame frameFromNormal(const V3& n) {
    const vf sign = (vf)(((vu)n.z & 0x80000000u) | (vu)broadcast(1.0f));
    const vf a = -1.0f / (sign + n.z);
    const vf b = n.x * n.y * a;
    return {{1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
}

// ---- The light sample (LightSampler::sample by power, AliasTable::sample, AreaLight::sample
// by area).

struct LightSample {
    vi valid;
    V3 point, wi;
    V3 normal;            // the light's
    vf coordinateScale;   // the light's (AreaLight::coordinateScale)
    vf pdf;  // selection included
    V3 radiance;
};

// Entry `index` of each lane's column: a permutation of one register when the column is
// padded to eight entries (few lights), a gather otherwise.
VERSOR_AVX2 vf lookup(const float* column, vi index, bool inRegister) {
    return inRegister ? (vf)_mm256_permutevar8x32_ps((__m256)load(column), (__m256i)index) : gather(column, index);
}
VERSOR_AVX2 vi lookup(const std::int32_t* column, vi index, bool inRegister) {
    if (inRegister) {
        vi v;
        std::memcpy(&v, column, sizeof v);
        return (vi)_mm256_permutevar8x32_epi32((__m256i)v, (__m256i)index);
    }
    return (vi)_mm256_mask_i32gather_epi32(_mm256_setzero_si256(), column, (__m256i)index, _mm256_set1_epi32(-1), 4);
}

VERSOR_AVX2 LightSample sampleLight(const WideAreaLights& lights, const V3& p, vf ux, vf uy) {
    constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;
    const bool inRegisters = lights.inRegisters();
    const std::int32_t bins = lights.lightCount();
    const vf u = minimum(ux >= 0.0f ? ux : 0.0f, broadcast(kOneMinusEpsilon));
    const vd8 x = __builtin_convertvector(u, vd8) * double(bins);
    vi bin = __builtin_convertvector(x, vi);
    bin = bin < bins - 1 ? bin : bins - 1;
    const vd8 fraction = x - __builtin_convertvector(bin, vd8);
    const vd8 threshold = __builtin_convertvector(lookup(lights.threshold(), bin, inRegisters), vd8);
    const vi keep = __builtin_convertvector(fraction < threshold, vi);
    const vi chosen = keep ? bin : lookup(lights.alias(), bin, inRegisters);
    const vd8 stretched = __builtin_convertvector(keep, vq8) ? fraction * gather(lights.keepStretch(), bin)
                                                            : (fraction - threshold) * gather(lights.aliasStretch(), bin);
    const vf remainder = minimum(__builtin_convertvector(stretched, vf), broadcast(kOneMinusEpsilon));
    const vf probability = lookup(lights.probability(), chosen, inRegisters);

#define at(field) lookup(lights.column(WideAreaLights::field), chosen, inRegisters)
    // Heitz's triangle map, then the point from its barycentrics.
    const vf halfSmaller = minimum(remainder, uy) / 2.0f;
    const vf b0 = remainder - halfSmaller, b1 = uy - halfSmaller, b2 = 1.0f - b0 - b1;
    LightSample s;
    s.point = {at(kP0X) * b0 + at(kP1X) * b1 + at(kP2X) * b2, at(kP0Y) * b0 + at(kP1Y) * b1 + at(kP2Y) * b2,
               at(kP0Z) * b0 + at(kP1Z) * b1 + at(kP2Z) * b2};
    const V3 d{s.point.x - p.x, s.point.y - p.y, s.point.z - p.z};
    const vf distanceSquared = dot(d, d);
    const vf distance = squareRoot(distanceSquared);
    const vf inverseDistance = 1.0f / distance;
    s.wi = {d.x * inverseDistance, d.y * inverseDistance, d.z * inverseDistance};
    const vf projected = -(at(kNormalX) * d.x + at(kNormalY) * d.y + at(kNormalZ) * d.z);
    const vf cosLight = projected * inverseDistance;
    vf pdf = (at(kInverseArea) * distanceSquared / absolute(projected)) * distance;
    pdf = pdf < std::numeric_limits<float>::infinity() ? pdf : 0.0f;
    s.valid = (distanceSquared > 0.0f) & (pdf != 0.0f) & ((at(kTwoSided) != 0.0f) | (cosLight > 0.0f));
    s.pdf = pdf * probability;
    s.valid &= s.pdf > 0.0f;
    s.radiance = {at(kRadianceR), at(kRadianceG), at(kRadianceB)};
    s.normal = {at(kNormalX), at(kNormalY), at(kNormalZ)};
    s.coordinateScale = at(kCoordinateScale);
#undef at
    return s;
}

}  // namespace

__attribute__((target("avx2"))) void shadeDiffuseWide(const WideAreaLights& lights, std::uint64_t pixelKey, int depth,
                                                      int rouletteStartDepth, const WideShadingPoints& in,
                                                      WideShadingResults& out) {
    constexpr float kInvPi = std::numbers::inv_pi_v<float>;
    constexpr float kPi = std::numbers::pi_v<float>;
    const V3 p{load(in.px), load(in.py), load(in.pz)};
    const vf coordinateScale = load(in.coordinateScale);
    const V3 wo{load(in.wox), load(in.woy), load(in.woz)};
    V3 ng{load(in.ngx), load(in.ngy), load(in.ngz)};
    V3 ns{load(in.nsx), load(in.nsy), load(in.nsz)};
    const vf albedoR = load(in.albedoR), albedoG = load(in.albedoG), albedoB = load(in.albedoB);
    vf throughputR = load(in.throughputR), throughputG = load(in.throughputG), throughputB = load(in.throughputB);
    vu sampleIndex;
    std::memcpy(&sampleIndex, in.sampleIndex, sizeof sampleIndex);
    const vu reversedIndex = reverseBits32(sampleIndex);
    const std::uint32_t slots = firstSlotOfShadingPoint(depth);

    // Two-sided: the side the ray arrived from.
    const vi flip = dot(wo, ng) < 0.0f;
    ng = select(flip, negated(ng), ng);
    ns = select(flip, negated(ns), ns);
    const Frame frame = frameFromNormal(ns);
    const V3 woLocal = frame.toLocal(wo);
    const vi woAbove = dot(wo, ng) > 0.0f;
    const V3 lightSide = select(woAbove, ng, negated(ng));

    // Next-event estimation (slot 0 of the point).
    vf ux, uy;
    sample2D(pixelKey, reversedIndex, slots + kLightSlot, ux, uy);
    const LightSample light = sampleLight(lights, p, ux, uy);
    const V3 wiLocal = frame.toLocal(light.wi);
    const vi sameSide = woLocal.z * wiLocal.z > 0.0f;
    const vf cosine = absolute(wiLocal.z) * kInvPi;
    const vf fR = sameSide ? albedoR * cosine : 0.0f, fG = sameSide ? albedoG * cosine : 0.0f,
             fB = sameSide ? albedoB * cosine : 0.0f;
    const vi reflects = (dot(light.wi, ng) > 0.0f) == woAbove;
    const vi notBlack = (fR != 0.0f) | (fG != 0.0f) | (fB != 0.0f);
    const V3 shadowOrigin = offsetRayOrigin(p, ng, light.wi, coordinateScale);
    // shadowRayTarget (ray_offset.h).
    const V3 target = offsetRayOrigin(light.point, light.normal, negated(light.wi), light.coordinateScale);
    const V3 toTarget{target.x - shadowOrigin.x, target.y - shadowOrigin.y, target.z - shadowOrigin.z};
    // The power heuristic against the BSDF's density for the same direction.
    const vf bsdfPdf = sameSide ? maximum(broadcast(0.0f), absolute(wiLocal.z)) * kInvPi : 0.0f;
    const vf a2 = light.pdf * light.pdf, b2 = bsdfPdf * bsdfPdf;
    const vf weight =
        a2 == std::numeric_limits<float>::infinity() ? 1.0f : (a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f);
    const vf scale = weight / light.pdf;
    store(out.hasShadowRay, light.valid & notBlack & reflects);
    store(out.shadowOriginX, shadowOrigin.x);
    store(out.shadowOriginY, shadowOrigin.y);
    store(out.shadowOriginZ, shadowOrigin.z);
    store(out.shadowDirectionX, toTarget.x);
    store(out.shadowDirectionY, toTarget.y);
    store(out.shadowDirectionZ, toTarget.z);
    store(out.shadowTMax, broadcast(1.0f - kShadowRayShortening));
    store(out.unoccludedR, throughputR * (fR * light.radiance.x) * scale);
    store(out.unoccludedG, throughputG * (fG * light.radiance.y) * scale);
    store(out.unoccludedB, throughputB * (fB * light.radiance.z) * scale);

    // The cosine-weighted continuation (slot 2): Shirley-Chiu's concentric disk, lifted.
    vf vx, vy;
    sample2D(pixelKey, reversedIndex, slots + kDirectionSlot, vx, vy);
    const vf ox = 2.0f * vx - 1.0f, oy = 2.0f * vy - 1.0f;
    const vi centre = (ox == 0.0f) & (oy == 0.0f);
    const vi xWedge = absolute(ox) > absolute(oy);
    const vf r = xWedge ? ox : oy, other = xWedge ? oy : ox;
    const vf t = (kPi / 4.0f) * (other / r);
    const vf t2 = t * t;
    const vf sine = ((-1.9515295891e-4f * t2 + 8.3321608736e-3f) * t2 - 1.6666654611e-1f) * t2 * t + t;
    const vf cosineT = ((2.443315711809948e-5f * t2 - 1.388731625493765e-3f) * t2 + 4.166664568298827e-2f) * t2 * t2 -
                       0.5f * t2 + 1.0f;
    const vf dx = centre ? 0.0f : r * (xWedge ? cosineT : sine);
    const vf dy = centre ? 0.0f : r * (xWedge ? sine : cosineT);
    const vf dzAbove = squareRoot(maximum(broadcast(0.0f), 1.0f - dx * dx - dy * dy));
    vi continues = (woLocal.z != 0.0f) & (dzAbove > 0.0f);
    const vf dz = woLocal.z < 0.0f ? -dzAbove : dzAbove;
    const V3 wi{frame.tangent.x * dx + frame.bitangent.x * dy + frame.normal.x * dz,
                frame.tangent.y * dx + frame.bitangent.y * dy + frame.normal.y * dz,
                frame.tangent.z * dx + frame.bitangent.z * dy + frame.normal.z * dz};
    // Weight = albedo: a black one ends the path; so does a reflection below the surface.
    continues &= (albedoR != 0.0f) | (albedoG != 0.0f) | (albedoB != 0.0f);
    continues &= (dot(wi, ng) > 0.0f) == woAbove;
    throughputR *= albedoR;
    throughputG *= albedoG;
    throughputB *= albedoB;
    const V3 origin = offsetRayOrigin(p, ng, wi, coordinateScale);

    // Russian roulette (slot 3).
    if (depth >= rouletteStartDepth && _mm256_movemask_ps((__m256)continues)) {
        const vf u = sample1D(pixelKey, reversedIndex, slots + kRouletteSlot);
        const vf survive = minimum(broadcast(1.0f), maximum(maximum(throughputR, throughputG), throughputB));
        continues &= ~(u >= survive);
        const vf reweight = 1.0f / survive;
        throughputR *= reweight;
        throughputG *= reweight;
        throughputB *= reweight;
    }
    store(out.continues, continues);
    store(out.originX, origin.x);
    store(out.originY, origin.y);
    store(out.originZ, origin.z);
    store(out.directionX, wi.x);
    store(out.directionY, wi.y);
    store(out.directionZ, wi.z);
    store(out.throughputR, throughputR);
    store(out.throughputG, throughputG);
    store(out.throughputB, throughputB);
    store(out.bsdfPdf, maximum(broadcast(0.0f), absolute(dz)) * kInvPi);
    store(out.lightSideX, lightSide.x);
    store(out.lightSideY, lightSide.y);
    store(out.lightSideZ, lightSide.z);
}

bool wideShadingSupported() {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
}

}  // namespace versor
