// checkExrFile: see the header. Pixels are decoded into float slices (any stored type converts),
// which is all a completeness check needs.
#include "renderer/image/exr_file_check.h"

#include <algorithm>
#include <exception>
#include <utility>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTestFile.h>
#include <OpenEXR/ImfTiledInputPart.h>

#include "renderer/core/input_file.h"
#include "renderer/image/exr_header_scan.h"

namespace versor {

namespace {

// Scan lines decoded per readPixels call: several compressed chunks (16 lines for ZIP, 32 for
// PIZ) at once, a few megabytes for the widest images.
constexpr int kStripLines = 64;

std::string oneLine(std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' ');
    while (!message.empty() && message.back() == ' ') message.pop_back();
    return message.empty() ? "unknown OpenEXR error" : message;
}

// A frame buffer of float slices for `channels` over `region`, backed by `storage`.
Imf::FrameBuffer floatSlices(const Imf::ChannelList& channels, const Imath::Box2i& region,
                             std::vector<std::vector<float>>& storage, bool tileCoordinates) {
    Imf::FrameBuffer frameBuffer;
    storage.clear();
    for (Imf::ChannelList::ConstIterator c = channels.begin(); c != channels.end(); ++c) {
        const int xs = std::max(1, c.channel().xSampling), ys = std::max(1, c.channel().ySampling);
        const std::size_t w = std::size_t(region.max.x - region.min.x) / std::size_t(xs) + 2;
        const std::size_t h = std::size_t(region.max.y - region.min.y) / std::size_t(ys) + 2;
        storage.emplace_back(w * h);
        frameBuffer.insert(
            c.name(), Imf::Slice::Make(Imf::FLOAT, storage.back().data(), region, sizeof(float), sizeof(float) * w, xs,
                                       ys, 0.0, tileCoordinates, tileCoordinates));
    }
    return frameBuffer;
}

void readScanlinePart(Imf::MultiPartInputFile& file, int partNumber) {
    Imf::InputPart part(file, partNumber);
    const Imf::Header& header = part.header();
    const Imath::Box2i& window = header.dataWindow();
    std::vector<std::vector<float>> storage;
    for (int y = window.min.y; y <= window.max.y; y += kStripLines) {
        const int last = std::min(window.max.y, y + kStripLines - 1);
        const Imath::Box2i strip({window.min.x, y}, {window.max.x, last});
        part.setFrameBuffer(floatSlices(header.channels(), strip, storage, false));
        part.readPixels(y, last);
    }
}

// Every tile of every level, one tile at a time (slices in tile coordinates).
void readTiledPart(Imf::MultiPartInputFile& file, int partNumber) {
    Imf::TiledInputPart part(file, partNumber);
    const Imath::Box2i tile({0, 0}, {int(part.tileXSize()) - 1, int(part.tileYSize()) - 1});
    std::vector<std::vector<float>> storage;
    part.setFrameBuffer(floatSlices(part.header().channels(), tile, storage, true));
    for (int ly = 0; ly < part.numYLevels(); ++ly)
        for (int lx = 0; lx < part.numXLevels(); ++lx) {
            if (!part.isValidLevel(lx, ly)) continue;
            for (int dy = 0; dy < part.numYTiles(ly); ++dy)
                for (int dx = 0; dx < part.numXTiles(lx); ++dx) part.readTile(dx, dy, lx, ly);
        }
}

}  // namespace

ExrFileCheck checkExrFile(const std::string& path, const std::string& attribute) {
    ExrFileCheck check;
    try {
        // Not opened at all unless regular: opening a FIFO blocks, a device reads forever.
        requireRegularFile(path);
        if (!Imf::isOpenExrFile(path.c_str())) {
            check.problem = "not an OpenEXR file";
            return check;
        }
        check.isExr = true;
        if (std::string problem = exrHeaderSizeProblem(path); !problem.empty()) {
            check.problem = std::move(problem);
            return check;
        }
        Imf::MultiPartInputFile file(path.c_str());
        check.headersRead = true;
        const Imf::Header& first = file.header(0);
        if (const Imf::Header::ConstIterator found = first.find(attribute); found != first.end()) {
            check.hasAttribute = true;
            check.attributeType = found.attribute().typeName();
            if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&found.attribute()))
                check.attributeValue = text->value();
        }
        for (int p = 0; p < file.parts(); ++p) {
            const std::string type = file.header(p).hasType() ? file.header(p).type() : std::string();
            if (type == Imf::DEEPSCANLINE || type == Imf::DEEPTILE) {
                check.deep = true;
                return check;
            }
            if (file.header(p).hasTileDescription())
                readTiledPart(file, p);
            else
                readScanlinePart(file, p);
        }
        check.pixelsRead = true;
    } catch (const InputFileError& e) {
        check.problem = e.reason();
    } catch (const std::exception& e) {
        check.problem = oneLine(e.what());
    } catch (...) {
        check.problem = "unknown OpenEXR error";
    }
    return check;
}

}  // namespace versor
