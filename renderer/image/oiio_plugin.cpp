// libversor_oiio: readImage()'s work and JPEG/TIFF encoding through OpenImageIO, in a module of
// its own that the renderer loads only when it needs one (see oiio_plugin_api.h). Failures are
// thrown as ReadFailure or EncodeFailure inside the module and returned as the answer's error at
// its edge.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "renderer/image/oiio_plugin_api.h"
#include "renderer/image/srgb.h"

namespace versor {

namespace {

struct ReadFailure {
    std::string reason;
};

struct EncodeFailure {
    std::string reason;
};

// OpenImageIO's messages can span several lines and repeat themselves (the plugin's reason,
// then the library's summary); one line, each part once, reads better inside an IoError.
std::string oneLine(const std::string& message) {
    std::vector<std::string> parts;
    std::size_t begin = 0;
    while (begin <= message.size()) {
        std::size_t end = message.find('\n', begin);
        if (end == std::string::npos) end = message.size();
        std::string part = message.substr(begin, end - begin);
        if (!part.empty() && std::find(parts.begin(), parts.end(), part) == parts.end())
            parts.push_back(std::move(part));
        begin = end + 1;
    }
    std::string joined;
    for (const std::string& p : parts) joined += (joined.empty() ? "" : "; ") + p;
    return joined.empty() ? "unknown OpenImageIO error" : joined;
}

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

bool istartsWith(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && iequals(s.substr(0, prefix.size()), prefix);
}

bool isIntegerFormat(OIIO::TypeDesc format) {
    return format.basetype != OIIO::TypeDesc::FLOAT && format.basetype != OIIO::TypeDesc::HALF &&
           format.basetype != OIIO::TypeDesc::DOUBLE;
}

// The decoding (encoded value in [0, 1] -> linear) the file's colour channels need, or an
// empty function when they are already linear.
std::function<double(double)> colourDecoder(const OIIO::ImageSpec& spec, ColorEncoding encoding) {
    if (encoding == ColorEncoding::Linear || !isIntegerFormat(spec.format)) return {};
    if (encoding == ColorEncoding::Srgb) return srgbToLinear;
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    if (iequals(space, "linear") || iequals(space, "scene_linear") || istartsWith(space, "lin_")) return {};
    if (istartsWith(space, "gamma")) {
        const double gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
        if (gamma > 0.0 && std::isfinite(gamma))
            return [gamma](double v) { return v > 0.0 ? std::pow(v, gamma) : 0.0; };
    }
    return srgbToLinear;
}

bool isAlpha(const OIIO::ImageSpec& spec, int channel) {
    const std::string& name = spec.channelnames[channel];
    return channel == spec.alpha_channel || name == "A" || name.ends_with(".A");
}

std::vector<std::string> channelNames(const OIIO::ImageSpec& spec) {
    std::vector<std::string> names;
    for (int c = 0; c < spec.nchannels; ++c) {
        std::string name = c < int(spec.channelnames.size()) ? spec.channelnames[c] : std::string();
        if (name.empty()) name = fmt::format("channel{}", c);
        if (std::find(names.begin(), names.end(), name) != names.end())
            throw ReadFailure{fmt::format("channel \"{}\" appears twice", name)};
        names.push_back(std::move(name));
    }
    return names;
}

// Reads integer pixels of `Code` (uint8 or uint16) and maps them through per-code tables, so
// each value is code / max rounded once and decoded exactly in double.
template <typename Code>
void readIntegerPixels(OIIO::ImageInput& in, std::vector<float>& out, const std::function<double(double)>& decode) {
    const OIIO::ImageSpec& spec = in.spec();
    const std::size_t count = out.size();
    std::vector<Code> codes(count);
    if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDescFromC<Code>::value(), codes.data()))
        throw ReadFailure{oneLine(in.geterror())};
    constexpr std::size_t kCodes = std::size_t{1} << (8 * sizeof(Code));
    std::vector<float> plain(kCodes), decoded(kCodes);
    for (std::size_t i = 0; i < kCodes; ++i) {
        const double v = double(i) / double(kCodes - 1);
        plain[i] = float(v);
        decoded[i] = float(decode ? decode(v) : v);
    }
    const int channels = spec.nchannels;
    std::vector<const float*> table(channels);
    for (int c = 0; c < channels; ++c) table[c] = isAlpha(spec, c) ? plain.data() : decoded.data();
    for (std::size_t i = 0; i < count; i += channels)
        for (int c = 0; c < channels; ++c) out[i + c] = table[c][codes[i + c]];
}

void readFloatPixels(OIIO::ImageInput& in, std::vector<float>& out, const std::function<double(double)>& decode) {
    const OIIO::ImageSpec& spec = in.spec();
    if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out.data()))
        throw ReadFailure{oneLine(in.geterror())};
    if (!decode) return;
    const int channels = spec.nchannels;
    for (int c = 0; c < channels; ++c) {
        if (isAlpha(spec, c)) continue;
        for (std::size_t i = std::size_t(c); i < out.size(); i += channels) out[i] = float(decode(double(out[i])));
    }
}

void readOpened(OIIO::ImageInput& in, ColorEncoding encoding, OiioDecodedImage& out) {
    const OIIO::ImageSpec& spec = in.spec();
    if (spec.deep) throw ReadFailure{"deep images are not supported"};
    if (spec.depth > 1) throw ReadFailure{"volume images are not supported"};
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw ReadFailure{
            fmt::format("image is empty ({} x {}, {} channels)", spec.width, spec.height, spec.nchannels)};
    out.channelNames = channelNames(spec);
    out.width = spec.width;
    out.height = spec.height;
    out.pixels.assign(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels), 0.0f);
    const std::function<double(double)> decode = colourDecoder(spec, encoding);
    if (spec.format == OIIO::TypeDesc::UINT8)
        readIntegerPixels<std::uint8_t>(in, out.pixels, decode);
    else if (spec.format == OIIO::TypeDesc::UINT16)
        readIntegerPixels<std::uint16_t>(in, out.pixels, decode);
    else
        readFloatPixels(in, out.pixels, decode);
}

void readImage(const std::string& path, ColorEncoding encoding, OiioDecodedImage& out) {
    out = OiioDecodedImage{};
    try {
        // Straight alpha, as stored: OpenImageIO would otherwise premultiply PNG colour by
        // alpha in encoded space, which is wrong once the colour is decoded to linear.
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
        if (!in) throw ReadFailure{oneLine(OIIO::geterror())};
        readOpened(*in, encoding, out);
        in->close();
        out.ok = true;
    } catch (const ReadFailure& failure) {
        out.error = failure.reason;
    } catch (const std::exception& e) {
        // Allocation failures for absurd headers, or exceptions escaping a format plugin.
        out.error = e.what();
    } catch (...) {
        out.error = "unknown exception in OpenImageIO";
    }
    if (!out.ok) {
        out.pixels = {};
        out.channelNames = {};
    }
}

// A file in memory for ImageOutput, readable and writable at any offset. OpenImageIO 2.4's own
// IOVecOutput only appends, and libtiff seeks back to write a directory's offset: its TIFFs
// come out with the header pointing at the wrong place.
class MemoryFile final : public OIIO::Filesystem::IOProxy {
public:
    explicit MemoryFile(std::vector<unsigned char>& bytes) : IOProxy("", Write), m_bytes(bytes) {}
    const char* proxytype() const override { return "versor-memory"; }
    size_t read(void* buffer, size_t size) override {
        const size_t n = pread(buffer, size, m_pos);
        m_pos += int64_t(n);
        return n;
    }
    size_t write(const void* buffer, size_t size) override {
        const size_t n = pwrite(buffer, size, m_pos);
        m_pos += int64_t(n);
        return n;
    }
    size_t pread(void* buffer, size_t size, int64_t offset) override {
        if (offset < 0 || size_t(offset) >= m_bytes.size()) return 0;
        const size_t n = std::min(size, m_bytes.size() - size_t(offset));
        std::copy_n(m_bytes.begin() + offset, n, static_cast<unsigned char*>(buffer));
        return n;
    }
    size_t pwrite(const void* buffer, size_t size, int64_t offset) override {
        if (offset < 0) return 0;
        if (size_t(offset) + size > m_bytes.size()) m_bytes.resize(size_t(offset) + size);
        std::copy_n(static_cast<const unsigned char*>(buffer), size, m_bytes.begin() + offset);
        return size;
    }
    size_t size() const override { return m_bytes.size(); }

private:
    std::vector<unsigned char>& m_bytes;
};

void encodeImage(const OiioEncodeRequest& request, OiioEncodedImage& out) {
    out = OiioEncodedImage{};
    try {
        const bool wide = !request.codes16.empty();
        OIIO::ImageSpec spec(request.width, request.height, request.channels,
                             wide ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
        // Tagged sRGB in the JPEG only: for a TIFF in memory, OpenImageIO 2.4 then writes the
        // Exif directory so that the file's main directory comes out without its image size.
        if (request.format == "jpeg") spec.attribute("oiio:ColorSpace", "sRGB");
        if (request.channels == 4) spec.alpha_channel = 3;
        // No date: OpenImageIO would stamp the current time into the file, and the same render
        // must give the same bytes.
        spec.attribute("DateTime", "");
        // JPEG at quality 95: no visible blocking in smooth renders at a modest size. TIFF
        // losslessly, with zip (deflate).
        spec.attribute("compression", request.format == "jpeg" ? "jpeg:95" : "zip");
        MemoryFile memory(out.bytes);
        // A name only to pick the format: the bytes go to `memory`.
        std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create("picture." + request.format, &memory);
        if (!output) throw EncodeFailure{oneLine(OIIO::geterror())};
        // Without proxy support the plugin would write a file of that name in the current folder.
        if (!output->supports("ioproxy")) throw EncodeFailure{"this OpenImageIO cannot encode it in memory"};
        const void* pixels = wide ? static_cast<const void*>(request.codes16.data()) : request.codes8.data();
        if (!output->open("picture." + request.format, spec) || !output->write_image(spec.format, pixels) ||
            !output->close())
            throw EncodeFailure{oneLine(output->geterror())};
        out.ok = true;
    } catch (const EncodeFailure& failure) {
        out.error = "cannot encode " + request.format + ": " + failure.reason;
    } catch (const std::exception& e) {
        out.error = e.what();
    } catch (...) {
        out.error = "unknown exception in OpenImageIO";
    }
    if (!out.ok) out.bytes = {};
}

constexpr OiioPluginApi kApi{kOiioPluginAbiVersion, &readImage, &encodeImage};

}  // namespace

}  // namespace versor

extern "C" __attribute__((visibility("default"))) const versor::OiioPluginApi* versorOiioPluginApi() {
    return &versor::kApi;
}
