#include "renderer/image/exr_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <mutex>
#include <vector>

#include <Imath/ImathMatrix.h>
#include <Imath/half.h>
#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfStringVectorAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <fmt/format.h>

#include "renderer/core/error.h"
#include "renderer/image/atomic_file.h"

namespace versor {

namespace {

// OpenEXR's output stream over an AtomicFile. The first failure is also kept here, because
// Imf::OutputFile's destructor (which writes the scan-line offset table) swallows exceptions.
class AtomicFileStream final : public Imf::OStream {
public:
    AtomicFileStream(AtomicFile& file, const std::string& path) : Imf::OStream(path.c_str()), m_file(file) {}

    void write(const char c[], int n) override {
        guard([&] { m_file.write(c, std::size_t(n)); });
    }
    uint64_t tellp() override { return m_file.tell(); }
    void seekp(uint64_t pos) override {
        guard([&] { m_file.seek(pos); });
    }

    /// Rethrows the first write error (an IoError naming the path and the OS reason), if any.
    void rethrowFailure() const {
        if (m_failure) std::rethrow_exception(m_failure);
    }

private:
    template <typename F>
    void guard(F&& operation) {
        try {
            operation();
        } catch (const std::exception& e) {
            if (!m_failure) m_failure = std::current_exception();
            throw Iex::IoExc(e.what());
        }
    }

    AtomicFile& m_file;
    std::exception_ptr m_failure;
};

Imf::Compression toImf(ExrCompression c) {
    switch (c) {
        case ExrCompression::None: return Imf::NO_COMPRESSION;
        case ExrCompression::Zip: return Imf::ZIP_COMPRESSION;
        case ExrCompression::Piz: return Imf::PIZ_COMPRESSION;
        case ExrCompression::Dwaa: return Imf::DWAA_COMPRESSION;
    }
    return Imf::ZIP_COMPRESSION;
}

ExrPixelType pixelTypeOf(const std::string& channel, const ExrWriteOptions& options) {
    const auto it = options.channelPixelTypes.find(channel);
    return it == options.channelPixelTypes.end() ? options.pixelType : it->second;
}

// Imath's M44f acts on row vectors, Versor's Mat4 on column vectors: store the transpose.
Imath::M44f toImath(const Mat4& m) {
    Imath::M44f r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] = static_cast<float>(m.m[j][i]);
    return r;
}

void insertAttribute(Imf::Header& header, const std::string& name, const ExrAttributeValue& value) {
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, std::string>)
                header.insert(name, Imf::StringAttribute(v));
            else if constexpr (std::is_same_v<T, int>)
                header.insert(name, Imf::IntAttribute(v));
            else if constexpr (std::is_same_v<T, float>)
                header.insert(name, Imf::FloatAttribute(v));
            else if constexpr (std::is_same_v<T, double>)
                header.insert(name, Imf::DoubleAttribute(v));
            else if constexpr (std::is_same_v<T, std::vector<std::string>>)
                header.insert(name, Imf::StringVectorAttribute(v));
            else
                header.insert(name, Imf::M44fAttribute(toImath(v)));
        },
        value);
}

void checkOptions(const std::string& path, const Image& image, const ExrWriteOptions& options) {
    if (image.empty())
        throw IoError(path, fmt::format("cannot write an empty image ({} x {}, {} channels)", image.width(),
                                        image.height(), image.channelCount()));
    for (const auto& [name, value] : options.attributes) {
        if (name.empty()) throw IoError(path, "header attribute names must not be empty");
        if (isWriterAttribute(name))
            throw IoError(path, fmt::format("header attribute \"{}\" is set by the writer and cannot be given", name));
    }
    for (const auto& [name, type] : options.channelPixelTypes)
        if (!image.findChannel(name))
            throw IoError(path, fmt::format("a pixel type is given for channel \"{}\", which the image lacks", name));
    if (options.threads < 1)
        throw IoError(path, fmt::format("the encoding thread count must be at least 1, got {}", options.threads));
    if (!(options.dwaCompressionLevel >= 0.0f) || !std::isfinite(options.dwaCompressionLevel))
        throw IoError(path, fmt::format("DWA compression level must be a finite number >= 0, got {}",
                                        options.dwaCompressionLevel));
}

Imf::Header makeHeader(const Image& image, const ExrWriteOptions& options) {
    Imf::Header header(image.width(), image.height());
    header.compression() = toImf(options.compression);
    header.lineOrder() = Imf::INCREASING_Y;
    if (options.compression == ExrCompression::Dwaa) header.dwaCompressionLevel() = options.dwaCompressionLevel;
    for (const std::string& name : image.channelNames()) {
        const bool half = pixelTypeOf(name, options) == ExrPixelType::Half;
        header.channels().insert(name, Imf::Channel(half ? Imf::HALF : Imf::FLOAT));
    }
    for (const auto& [name, value] : options.attributes) insertAttribute(header, name, value);
    return header;
}

// Rounds to the nearest half, saturating finite values beyond the half range so a very bright
// pixel stays bright instead of turning into an infinity that poisons later filtering.
Imath::half toHalf(float v) {
    constexpr float kHalfMax = 65504.0f;
    if (std::isfinite(v)) v = std::clamp(v, -kHalfMax, kHalfMax);
    return Imath::half(v);
}

}  // namespace

bool isWriterAttribute(std::string_view name) {
    // The required ones, plus those of tiled and multi-part files, and DWA's level.
    // clang-format off
    constexpr std::array<std::string_view, 14> kWriterAttributes = {
        "channels", "compression", "dataWindow", "displayWindow", "lineOrder", "pixelAspectRatio",
        "screenWindowCenter", "screenWindowWidth", "tiles", "type", "name", "version", "chunkCount",
        "dwaCompressionLevel"};
    // clang-format on
    return std::find(kWriterAttributes.begin(), kWriterAttributes.end(), name) != kWriterAttributes.end();
}

void roundHalfChannels(Image& image, const ExrWriteOptions& options) {
    const std::size_t channels = std::size_t(image.channelCount());
    std::vector<std::size_t> halfChannels;
    for (std::size_t c = 0; c < channels; ++c)
        if (pixelTypeOf(image.channelNames()[c], options) == ExrPixelType::Half) halfChannels.push_back(c);
    const std::span<float> data = image.data();
    for (std::size_t p = 0; p < data.size(); p += channels)
        for (const std::size_t c : halfChannels) data[p + c] = float(toHalf(data[p + c]));
}

namespace {

// Half channels are converted into `halves` (all half channels of a pixel side by side);
// float channels are read in place from the image.
Imf::FrameBuffer makeFrameBuffer(const Image& image, const ExrWriteOptions& options, std::vector<Imath::half>& halves) {
    const std::size_t width = std::size_t(image.width()), height = std::size_t(image.height());
    const std::size_t channels = std::size_t(image.channelCount());
    std::vector<int> halfChannels;
    for (int c = 0; c < image.channelCount(); ++c)
        if (pixelTypeOf(image.channelNames()[c], options) == ExrPixelType::Half) halfChannels.push_back(c);
    const std::size_t perPixel = halfChannels.size();
    halves.resize(width * height * perPixel);
    const std::span<const float> data = image.data();
    for (std::size_t p = 0; p < width * height; ++p)
        for (std::size_t k = 0; k < perPixel; ++k)
            halves[p * perPixel + k] = toHalf(data[p * channels + halfChannels[k]]);

    Imf::FrameBuffer frameBuffer;
    // OpenEXR only reads through these pointers when writing, but its Slice takes char*.
    char* floatBase = reinterpret_cast<char*>(const_cast<float*>(data.data()));
    char* halfBase = reinterpret_cast<char*>(halves.data());
    std::size_t nextHalf = 0;
    for (int c = 0; c < image.channelCount(); ++c) {
        const std::string& name = image.channelNames()[c];
        if (nextHalf < perPixel && halfChannels[nextHalf] == c) {
            const std::size_t xStride = perPixel * sizeof(Imath::half);
            frameBuffer.insert(
                name, Imf::Slice(Imf::HALF, halfBase + nextHalf * sizeof(Imath::half), xStride, xStride * width));
            ++nextHalf;
        } else {
            const std::size_t xStride = channels * sizeof(float);
            frameBuffer.insert(
                name, Imf::Slice(Imf::FLOAT, floatBase + std::size_t(c) * sizeof(float), xStride, xStride * width));
        }
    }
    return frameBuffer;
}

// OpenEXR runs a file's compression tasks on its process-wide thread pool, which starts with no
// threads (everything on the calling thread). It grows to the most threads any write has asked
// for and never shrinks, so a write in flight never loses its workers.
void ensureEncodingThreads(int threads) {
    static std::mutex mutex;
    const std::lock_guard lock(mutex);
    if (Imf::globalThreadCount() < threads) Imf::setGlobalThreadCount(threads);
}

}  // namespace

void writeExr(const std::string& path, const Image& image, const ExrWriteOptions& options) {
    writeExrUncommitted(path, image, options)->commit();
}

std::unique_ptr<AtomicFile> writeExrUncommitted(const std::string& path, const Image& image,
                                                const ExrWriteOptions& options) {
    checkOptions(path, image, options);
    // Iex::BaseExc (OpenEXR's errors) derives from std::exception, as does bad_alloc.
    Imf::Header header;
    std::vector<Imath::half> halves;
    Imf::FrameBuffer frameBuffer;
    try {
        header = makeHeader(image, options);
        frameBuffer = makeFrameBuffer(image, options, halves);
    } catch (const std::exception& e) {
        throw IoError(path, e.what());
    }
    auto file = std::make_unique<AtomicFile>(path);
    AtomicFileStream stream(*file, path);
    try {
        // With threads, the pool's workers compress while this thread waits; 0 is OpenEXR's
        // serial path on this thread.
        const int threads = options.threads > 1 ? options.threads : 0;
        if (threads > 0) ensureEncodingThreads(threads);
        Imf::OutputFile out(stream, header, threads);
        out.setFrameBuffer(frameBuffer);
        out.writePixels(image.height());
    } catch (const std::exception& e) {
        stream.rethrowFailure();  // the OS's reason, when there is one, says more than OpenEXR's
        throw IoError(path, e.what());
    }
    stream.rethrowFailure();  // a failure inside ~OutputFile, which swallows exceptions
    return file;
}

}  // namespace versor
