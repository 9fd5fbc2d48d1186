#include "renderer/image/exr_header_reader.h"

#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfMatrixAttribute.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>

#include "renderer/core/error.h"
#include "renderer/core/input_file.h"
#include "renderer/image/exr_header_scan.h"

namespace versor {

namespace {

// Imath's M44f acts on row vectors, Versor's Mat4 on column vectors: the file holds the
// transpose (exr_writer.h).
Mat4 fromImath(const Imath::M44f& m) {
    Mat4 r;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) r.m[row][column] = double(m[column][row]);
    return r;
}

ExrCompression compressionOf(Imf::Compression compression) {
    switch (compression) {
        case Imf::NO_COMPRESSION: return ExrCompression::None;
        case Imf::PIZ_COMPRESSION: return ExrCompression::Piz;
        case Imf::DWAA_COMPRESSION:
        case Imf::DWAB_COMPRESSION: return ExrCompression::Dwaa;
        default: return ExrCompression::Zip;
    }
}

}  // namespace

ExrHeader readExrHeader(const std::string& path) {
    requireRegularFile(path);
    if (const std::string problem = exrHeaderSizeProblem(path); !problem.empty()) throw IoError(path, problem);
    ExrHeader result;
    try {
        Imf::InputFile file(path.c_str());
        const Imf::Header& header = file.header();
        for (auto it = header.begin(); it != header.end(); ++it) {
            const std::string name = it.name();
            if (isWriterAttribute(name)) continue;
            const Imf::Attribute& a = it.attribute();
            if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&a))
                result.attributes[name] = s->value();
            else if (const auto* i = dynamic_cast<const Imf::IntAttribute*>(&a))
                result.attributes[name] = i->value();
            else if (const auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a))
                result.attributes[name] = f->value();
            else if (const auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a))
                result.attributes[name] = d->value();
            else if (const auto* m = dynamic_cast<const Imf::M44fAttribute*>(&a))
                result.attributes[name] = fromImath(m->value());
            else if (const auto* v = dynamic_cast<const Imf::StringVectorAttribute*>(&a))
                result.attributes[name] = v->value();
        }
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it)
            result.channelPixelTypes[it.name()] =
                it.channel().type == Imf::HALF ? ExrPixelType::Half : ExrPixelType::Float;
        result.compression = compressionOf(header.compression());
    } catch (const std::exception& e) {
        throw IoError(path, e.what());
    }
    return result;
}

}  // namespace versor
