// Scene-linear images -> pictures for an sRGB display, through OpenColorIO with the config that
// ships in renderer/image/ocio/versor.ocio (compiled in, see there for what each view is). Every
// user-facing picture goes through here: PNG/JPEG/TIFF frames, the preview PNG, the turntable's
// contact sheet and preview frames, compare's thumbnails. The EXR stays scene-linear.
//
// OCIO's optimised float CPU processor is used: the same input gives the same bytes for a given
// build on a given machine (it may pick SIMD code paths by CPU), not necessarily across machines.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/image/image.h"

namespace versor {

/// The views of the config's sRGB display.
enum class DisplayView {
    /// Clipped to [0, 1], exact piecewise sRGB OETF (Blender's "Standard").
    Standard,
    /// The ACES 1.0 SDR-video output transform: a filmic tone scale that rolls highlights off.
    Filmic,
};

/// The views' names as users write them, in DisplayView order.
inline constexpr std::string_view kDisplayViewNames[] = {"standard", "filmic"};

/// The name of `view` ("standard", "filmic").
std::string_view displayViewName(DisplayView view);

/// The view called `name` (exact, lower case), if there is one.
std::optional<DisplayView> parseDisplayView(std::string_view name);

/// The largest exposure, in stops either way, a scene or command line may ask for: 2^64 is
/// already far beyond anything a view shows as other than black or white.
inline constexpr double kMaxExposureStops = 64;

/// How a picture is made from a scene-linear image.
struct DisplayOptions {
    /// Filmic by default: renders hold light sources and highlights far above 1, which the
    /// standard view clips to flat white.
    DisplayView view = DisplayView::Filmic;
    /// Exposure in stops: values are multiplied by 2^exposure before the view.
    double exposure = 0.0;
};

/// Whether a picture keeps the image's alpha.
enum class DisplayAlpha { Drop, Keep };

/// Display-encoded values in [0, 1], interleaved, rows from the top.
struct DisplayPixels {
    int width = 0, height = 0;
    /// 3 (RGB) or 4 (RGBA).
    int channels = 3;
    std::vector<float> values;
};

/// The colour of `image` (see Image::rgbChannels()) through the view at the exposure. With
/// DisplayAlpha::Keep and an "A" channel the result is RGBA with straight alpha: the colour,
/// premultiplied as rendered, is divided by alpha before the view (a pixel of alpha 0 is black),
/// and alpha, clamped to [0, 1], is stored linear. NaN counts as 0, +infinity as the largest
/// half value (white in both views). Throws versor::Error if the image has no colour channels,
/// the exposure is not finite, or the shipped config cannot be used (naming it).
DisplayPixels toDisplay(const Image& image, const DisplayOptions& options, DisplayAlpha alpha);

/// Display values -> 8-bit codes: floor(255 v + 0.5), v clamped to [0, 1] (NaN gives 0).
std::vector<std::uint8_t> displayCodes8(std::span<const float> values);

/// Display values -> 16-bit codes: floor(65535 v + 0.5), v clamped to [0, 1] (NaN gives 0).
std::vector<std::uint16_t> displayCodes16(std::span<const float> values);

/// The shipped config's text, as compiled in.
std::string_view shippedOcioConfig();

/// Checks that `text` is an OpenColorIO config that validates and has the display "sRGB" with
/// both views; throws versor::Error "<name>: ..." saying what is wrong otherwise. The shipped
/// config goes through the same check (named "renderer/image/ocio/versor.ocio (compiled into
/// versor)") before its first use. The environment variable OCIO is never consulted.
void checkOcioConfig(std::string_view text, std::string_view name);

}  // namespace versor
