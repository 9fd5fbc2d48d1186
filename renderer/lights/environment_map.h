// An equirectangular (latitude-longitude) radiance image for the environment, with the
// direction <-> image mapping and a distribution for importance sampling it.
//
// Mapping, in environment space (right-handed, y up), for a direction (x, y, z) of any length:
//   phi   = atan2(x, -z)                 in [-pi, pi]   (0 looking down -z, +pi/2 at +x)
//   theta = atan2(sqrt(x^2 + z^2), y)    in [0, pi]     (0 straight up, +y)
//   u = 0.5 + phi / (2 pi),  v = theta / pi,  both in [0, 1]
//   pixel column = floor(u * width) mod width, row = min(floor(v * height), height - 1)
// Inverse: (x, y, z) = (sin theta sin phi, cos theta, -sin theta cos phi).
// So row 0 is the top of the image and looks straight up, the image centre looks down -z,
// u = 0.75 is +x and u = 0.25 is -x, and the seam (left and right edges) is +z. Seen from inside,
// looking down -z with y up, +x is on the right: the image appears unmirrored.
//
// Radiance is constant over each pixel (nearest lookup), which is exactly the structure of the
// sampling density, so the estimator's ratio radiance / pdf is as flat as it can be.
#pragma once

#include <cstddef>
#include <vector>

#include "renderer/lights/distribution_2d.h"
#include "renderer/math/rgb.h"
#include "renderer/math/vec2.h"
#include "renderer/math/vec3.h"

namespace versor {

class EnvironmentMap {
public:
    /// Radiance and sampling density in one direction.
    struct Lookup {
        /// Radiance of the pixel the direction falls in.
        Rgb radiance;
        /// Solid-angle density of sampleUv() mapped to directions; 0 at the poles.
        float pdf = 0.0f;
    };

    /// `pixels` holds height rows of width radiances (W/(m^2 sr), linear Rec.709), row 0 at the
    /// top. Builds the sampling distribution, weighted by luminance times the solid angle of
    /// each pixel (proportional to luminance * sin theta averaged over the pixel's row).
    /// Throws versor::Error for a zero size, a pixel count other than width * height, or a
    /// pixel that is not finite and non-negative (naming its column and row).
    EnvironmentMap(std::size_t width, std::size_t height, std::vector<Rgb> pixels);

    /// Image width in pixels (columns, along u).
    std::size_t width() const { return m_width; }
    /// Image height in pixels (rows, along v; row 0 is the top).
    std::size_t height() const { return m_height; }
    /// The radiance of pixel (column x, row y); x < width, y < height.
    const Rgb& pixel(std::size_t x, std::size_t y) const { return m_pixels[y * m_width + x]; }

    /// (u, v) of an environment-space direction (see the mapping above); direction != 0.
    static Vec2 directionToUv(const Vec3& direction);
    /// The unit environment-space direction of (u, v).
    static Vec3 uvToDirection(const Vec2& uv);

    /// Radiance and density in an environment-space direction of any non-zero length; black
    /// and 0 for a zero or non-finite direction.
    Lookup lookup(const Vec3& direction) const;
    /// An (u, v) point distributed by the importance-sampling distribution, from u in [0, 1)^2.
    Vec2f sampleUv(const Vec2f& u) const { return m_distribution.sample(u).point; }
    /// Integral of luminance(radiance) over the sphere of directions (luminance units, per m^2).
    double integratedLuminance() const { return m_integratedLuminance; }

private:
    std::size_t m_width = 0, m_height = 0;
    std::vector<Rgb> m_pixels;
    Distribution2D m_distribution;
    double m_integratedLuminance = 0.0;
};

}  // namespace versor
