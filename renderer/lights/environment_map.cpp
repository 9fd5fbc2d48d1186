// EnvironmentMap: see the header for the mapping. Densities: (u, v) -> (phi, theta) scales area
// by 2 pi * pi, and d omega = sin theta d theta d phi, so p_omega = p_uv / (2 pi^2 sin theta).
#include "renderer/lights/environment_map.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {
namespace {

constexpr double kPiD = std::numbers::pi;

std::vector<Rgb> checkedPixels(std::size_t width, std::size_t height, std::vector<Rgb> pixels) {
    if (width == 0 || height == 0)
        throw Error(fmt::format("environment image: size is {} x {}; both must be at least 1", width, height));
    if (pixels.size() / width != height || pixels.size() % width != 0)
        throw Error(fmt::format("environment image: {} x {} needs {} pixels, got {}", width, height, width * height,
                                pixels.size()));
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const Rgb& p = pixels[i];
        if (!isFinite(p) || p.x < 0.0f || p.y < 0.0f || p.z < 0.0f)
            throw Error(
                fmt::format("environment image: pixel ({}, {}) (column, row) is ({}, {}, {}); radiance must be "
                            "finite and non-negative",
                            i % width, i / width, p.x, p.y, p.z));
    }
    return pixels;
}

// Row y spans theta in [pi y / h, pi (y + 1) / h]; its share of the sphere per unit of u is
// cos(theta0) - cos(theta1), the exact integral of sin theta over the row.
double rowSolidAngleFactor(std::size_t y, std::size_t height) {
    const double theta0 = kPiD * double(y) / double(height), theta1 = kPiD * double(y + 1) / double(height);
    return std::cos(theta0) - std::cos(theta1);
}

std::vector<float> samplingWeights(std::size_t width, std::size_t height, const std::vector<Rgb>& pixels) {
    std::vector<float> weights(pixels.size());
    for (std::size_t y = 0; y < height; ++y) {
        const double rowFactor = rowSolidAngleFactor(y, height);
        for (std::size_t x = 0; x < width; ++x)
            weights[y * width + x] = float(double(luminance(pixels[y * width + x])) * rowFactor);
    }
    return weights;
}

double integrateLuminance(std::size_t width, std::size_t height, const std::vector<Rgb>& pixels) {
    double sum = 0.0;
    for (std::size_t y = 0; y < height; ++y) {
        double row = 0.0;
        for (std::size_t x = 0; x < width; ++x) row += double(luminance(pixels[y * width + x]));
        sum += row * rowSolidAngleFactor(y, height);
    }
    return sum * 2.0 * kPiD / double(width);  // each pixel spans 2 pi / width in phi
}

}  // namespace

EnvironmentMap::EnvironmentMap(std::size_t width, std::size_t height, std::vector<Rgb> pixels)
    : m_width(width), m_height(height), m_pixels(checkedPixels(width, height, std::move(pixels))),
      m_distribution(samplingWeights(width, height, m_pixels), width, height),
      m_integratedLuminance(integrateLuminance(width, height, m_pixels)) {}

Vec2 EnvironmentMap::directionToUv(const Vec3& d) {
    const double phi = std::atan2(d.x, -d.z);
    // atan2 rather than acos(y): accurate near the poles and independent of |d|.
    const double theta = std::atan2(std::sqrt(d.x * d.x + d.z * d.z), d.y);
    return {0.5 + phi / (2.0 * kPiD), theta / kPiD};
}

Vec3 EnvironmentMap::uvToDirection(const Vec2& uv) {
    const double phi = 2.0 * kPiD * (uv.x - 0.5), theta = kPiD * uv.y;
    const double sinTheta = std::sin(theta);
    return {sinTheta * std::sin(phi), std::cos(theta), -sinTheta * std::cos(phi)};
}

EnvironmentMap::Lookup EnvironmentMap::lookup(const Vec3& d) const {
    if (!isFinite(d)) return {};
    const double r = std::sqrt(d.x * d.x + d.z * d.z);
    const double len = std::sqrt(r * r + d.y * d.y);
    if (!(len > 0.0)) return {};
    const Vec2 uv = directionToUv(d);
    // u = 1 is phi = pi, the same meridian as u = 0: wrap rather than clamp.
    std::size_t x = std::min(std::size_t(std::max(0.0, uv.x * double(m_width))), m_width);
    if (x == m_width) x = 0;
    const std::size_t y = std::min(std::size_t(std::max(0.0, uv.y * double(m_height))), m_height - 1);
    Lookup result;
    result.radiance = pixel(x, y);
    const double sinTheta = r / len;
    if (sinTheta > 0.0) {
        const float pdf = float(double(m_distribution.cellPdf(x, y)) / (2.0 * kPiD * kPiD * sinTheta));
        // Within float range of a pole the density overflows; no sample is reported there.
        if (std::isfinite(pdf)) result.pdf = pdf;
    }
    return result;
}

}  // namespace versor
