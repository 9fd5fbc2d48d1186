// Resume checks on real files in a temporary folder: complete frames written by writeExr (the
// renderer's own writer, half and float channels), the same frames cut short at many places,
// stale and missing render keys, things that are not EXR files, tiled, mip-mapped and
// multi-part files written through OpenImageIO, and the atomic writer's temporaries.
#include "renderer/sequence/frame_resume.h"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "renderer/core/error.h"
#include "renderer/core/this_machine.h"
#include "renderer/image/atomic_file.h"
#include "renderer/image/exr_writer.h"
#include "renderer/image/png_writer.h"
#include "tests/unit/image/temp_dir.h"

namespace versor {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

constexpr const char* kKey = "3f2a9c0d11e4b7a8";

// Seeded noise, so compressed files have as many bytes as pixels and a cut lands in pixel data.
Image noiseImage(int width, int height, std::vector<std::string> channels) {
    Image image(width, height, std::move(channels));
    std::mt19937 random(42);
    std::uniform_real_distribution<float> value(0.0f, 4.0f);
    for (float& v : image.data()) v = value(random);
    return image;
}

ExrWriteOptions withKey(const std::string& key, ExrCompression compression = ExrCompression::Zip) {
    ExrWriteOptions options;
    options.compression = compression;
    options.attributes[kRenderKeyAttribute] = key;
    return options;
}

void writeFrame(const std::string& path, const ExrWriteOptions& options, int width = 64, int height = 48) {
    writeExr(path, noiseImage(width, height, {"R", "G", "B", "A"}), options);
}

std::vector<char> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void truncateTo(const std::string& path, std::uintmax_t size) { fs::resize_file(path, size); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Writes a tiled (optionally mip-mapped) EXR with the render key through OpenImageIO, which
// Versor's own writer never produces, so that the tiled reading path is exercised.
void writeTiledExr(const std::string& path, bool mipmapped) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(64, 40, 3, OIIO::TypeDesc::HALF);
    spec.tile_width = 16;
    spec.tile_height = 16;
    spec.attribute(kRenderKeyAttribute, kKey);
    spec.attribute("compression", "zip");
    if (mipmapped) spec.attribute("textureformat", "Plain Texture");  // OpenImageIO's switch to MIPMAP_LEVELS
    ASSERT_TRUE(out->open(path, spec)) << out->geterror();
    for (int level = 0;; ++level) {
        std::vector<float> pixels(std::size_t(spec.width) * spec.height * 3);
        std::mt19937 random(level);
        for (float& v : pixels) v = std::uniform_real_distribution<float>(0.0f, 1.0f)(random);
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
        if (!mipmapped || (spec.width == 1 && spec.height == 1)) break;
        spec.width = std::max(1, spec.width / 2);
        spec.height = std::max(1, spec.height / 2);
        spec.full_width = spec.width;
        spec.full_height = spec.height;
        ASSERT_TRUE(out->open(path, spec, OIIO::ImageOutput::AppendMIPLevel)) << out->geterror();
    }
    ASSERT_TRUE(out->close());
}

// The number of subimages and of MIP levels of subimage 0, as OpenImageIO sees the file.
std::pair<int, int> partsAndLevels(const std::string& path) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) return {0, 0};
    int parts = 0, levels = 0;
    while (in->seek_subimage(parts, 0)) ++parts;
    while (in->seek_subimage(0, levels)) ++levels;
    in->geterror();
    return {parts, levels};
}

TEST(FrameResume, NoFileIsMissing) {
    const TempDir dir;
    const FrameStatus status = inspectExistingFrame(dir.file("shot.0001.exr"), kKey);
    EXPECT_EQ(status.state, FrameState::Missing);
    EXPECT_EQ(status.reason, "no file");
    EXPECT_FALSE(status.isComplete());
}

TEST(FrameResume, DanglingSymlinkIsMissing) {
    const TempDir dir;
    fs::create_symlink(dir.file("nowhere.exr"), dir.file("shot.0001.exr"));
    EXPECT_EQ(inspectExistingFrame(dir.file("shot.0001.exr"), kKey).state, FrameState::Missing);
}

TEST(FrameResume, FrameWithTheExpectedKeyIsComplete) {
    const TempDir dir;
    const std::string path = dir.file("shot.0001.exr");
    writeFrame(path, withKey(kKey));
    const FrameStatus status = inspectExistingFrame(path, kKey);
    EXPECT_EQ(status.state, FrameState::Complete) << status.reason;
    EXPECT_TRUE(status.isComplete());
    EXPECT_EQ(status.reason, "complete, with the expected versor:renderKey");
}

TEST(FrameResume, HalfAndFloatChannelsAsTheRendererWritesThemAreComplete) {
    const TempDir dir;
    const std::string path = dir.file("shot.0002.exr");
    ExrWriteOptions options = withKey(kKey, ExrCompression::Piz);
    options.pixelType = ExrPixelType::Half;
    options.channelPixelTypes["Z"] = ExrPixelType::Float;
    options.channelPixelTypes["variance.R"] = ExrPixelType::Float;
    writeExr(path, noiseImage(33, 17, {"R", "G", "B", "A", "Z", "variance.R"}), options);
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Complete);
}

TEST(FrameResume, DifferentKeyIsStaleNamingBothKeys) {
    const TempDir dir;
    const std::string path = dir.file("shot.0001.exr");
    writeFrame(path, withKey("0123456789abcdef"));
    const FrameStatus status = inspectExistingFrame(path, kKey);
    EXPECT_EQ(status.state, FrameState::Stale);
    EXPECT_EQ(status.reason,
              "rendered with other settings: its versor:renderKey is \"0123456789abcdef\", this render's is "
              "\"3f2a9c0d11e4b7a8\"");
}

TEST(FrameResume, MissingKeyIsStale) {
    const TempDir dir;
    const std::string path = dir.file("shot.0001.exr");
    writeFrame(path, ExrWriteOptions{});
    const FrameStatus status = inspectExistingFrame(path, kKey);
    EXPECT_EQ(status.state, FrameState::Stale);
    EXPECT_EQ(status.reason, "has no versor:renderKey (written by another program or an older Versor)");
}

TEST(FrameResume, KeyThatIsNotAStringIsStale) {
    const TempDir dir;
    const std::string path = dir.file("shot.0001.exr");
    ExrWriteOptions options;
    options.attributes[kRenderKeyAttribute] = 12345;
    writeFrame(path, options);
    const FrameStatus status = inspectExistingFrame(path, kKey);
    EXPECT_EQ(status.state, FrameState::Stale);
    EXPECT_TRUE(contains(status.reason, "versor:renderKey is of type int, not a string")) << status.reason;
}

TEST(FrameResume, EmptyExpectedKeyMatchesNothing) {
    const TempDir dir;
    const std::string path = dir.file("shot.0001.exr");
    writeFrame(path, withKey(""));
    EXPECT_EQ(inspectExistingFrame(path, "").state, FrameState::Stale);
}

TEST(FrameResume, FrameCutShortAnywhereIsPartial) {
    const TempDir dir;
    const std::string path = dir.file("shot.0001.exr");
    for (const ExrCompression compression : {ExrCompression::None, ExrCompression::Zip, ExrCompression::Piz}) {
        writeFrame(path, withKey(kKey, compression));
        ASSERT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Complete);
        const std::vector<char> bytes = readBytes(path);
        const std::size_t size = bytes.size();
        // The last byte, the middle of the pixels, the line offset table, the header.
        for (const std::size_t cut :
             {size - 1, size - 100, size / 2, size / 5, std::size_t{400}, std::size_t{10}, std::size_t{3}}) {
            std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(cut));
            ASSERT_EQ(fs::file_size(path), cut);
            const FrameStatus status = inspectExistingFrame(path, kKey);
            EXPECT_EQ(status.state, FrameState::Partial)
                << "compression " << int(compression) << ", " << cut << " of " << size << " bytes: " << status.reason;
        }
    }
}

TEST(FrameResume, CutInPixelDataNamesTheReadError) {
    const TempDir dir;
    const std::string path = dir.file("shot.0001.exr");
    writeFrame(path, withKey(kKey, ExrCompression::None));
    truncateTo(path, fs::file_size(path) - 1);
    const FrameStatus status = inspectExistingFrame(path, kKey);
    EXPECT_EQ(status.state, FrameState::Partial);
    // The header (and its key) is intact: the verdict comes from reading the pixels.
    EXPECT_TRUE(status.reason.starts_with("cut short or damaged: ")) << status.reason;
}

TEST(FrameResume, LargeFrameIsReadInStripsToTheLastLine) {
    // 2048 x 512 RGB float is 12 MiB: several strips, the cut in the last one.
    const TempDir dir;
    const std::string path = dir.file("big.exr");
    ExrWriteOptions options = withKey(kKey, ExrCompression::None);
    const Image image = noiseImage(2048, 512, {"R", "G", "B"});
    writeExr(path, image, options);
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Complete);
    truncateTo(path, fs::file_size(path) - 1);
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Partial);
}

TEST(FrameResume, FileThatIsNotAnExrIsPartial) {
    const TempDir dir;
    const std::string text = dir.file("notes.exr");
    std::ofstream(text) << "this is not an image";
    EXPECT_EQ(inspectExistingFrame(text, kKey).state, FrameState::Partial);
    EXPECT_EQ(inspectExistingFrame(text, kKey).reason, "not an OpenEXR file");

    // A PNG under an .exr name: a readable image, but not the EXR a frame must be.
    const std::string png = dir.file("preview.exr");
    writePng(png, 2, 2, 3, std::vector<std::uint8_t>(12, 128));
    EXPECT_EQ(inspectExistingFrame(png, kKey).state, FrameState::Partial);
    EXPECT_EQ(inspectExistingFrame(png, kKey).reason, "not an OpenEXR file");

    const std::string empty = dir.file("empty.exr");
    std::ofstream{empty};
    EXPECT_EQ(inspectExistingFrame(empty, kKey).state, FrameState::Partial);
    EXPECT_EQ(inspectExistingFrame(empty, kKey).reason, "an empty file");
}

// A picture records no render key: any complete file under its name is done, an empty one or a
// folder is not.
TEST(FrameResume, PictureFrameThatExistsIsCompleteWhateverItsKey) {
    const TempDir dir;
    const std::string png = dir.file("shot.0001.png");
    writePng(png, 2, 2, 3, std::vector<std::uint8_t>(12, 128));
    const FrameStatus status = inspectExistingFrame(png, kKey);
    EXPECT_EQ(status.state, FrameState::Complete) << status.reason;
    EXPECT_EQ(status.reason, "a picture, written atomically (pictures record no render key)");
    EXPECT_TRUE(inspectExistingFrame(png, "another key").isComplete());
    const std::string empty = dir.file("shot.0002.jpg");
    std::ofstream{empty};
    EXPECT_EQ(inspectExistingFrame(empty, kKey).state, FrameState::Partial);
    fs::create_directory(dir.file("shot.0003.tif"));
    EXPECT_EQ(inspectExistingFrame(dir.file("shot.0003.tif"), kKey).state, FrameState::Partial);
    EXPECT_EQ(inspectExistingFrame(dir.file("shot.0004.png"), kKey).state, FrameState::Missing);
}

TEST(FrameResume, FolderUnderTheFramesNameIsPartial) {
    const TempDir dir;
    fs::create_directory(dir.file("shot.0001.exr"));
    const FrameStatus status = inspectExistingFrame(dir.file("shot.0001.exr"), kKey);
    EXPECT_EQ(status.state, FrameState::Partial);
    EXPECT_EQ(status.reason, "a folder, not a file");
}

// A FIFO under a frame's name is never opened (that would block the resume forever).
TEST(FrameResume, FifoUnderTheFramesNameIsPartialWithoutBlocking) {
    const TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("shot.0001.exr").c_str(), 0600), 0);
    const FrameStatus status = inspectExistingFrame(dir.file("shot.0001.exr"), kKey);
    EXPECT_EQ(status.state, FrameState::Partial);
    EXPECT_EQ(status.reason, "not a regular file (a FIFO)");
}

TEST(FrameResume, UnreadableFileIsPartial) {
    if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
    const TempDir dir;
    const std::string path = dir.file("shot.0001.exr");
    writeFrame(path, withKey(kKey));
    fs::permissions(path, fs::perms::none);
    const FrameStatus status = inspectExistingFrame(path, kKey);
    EXPECT_EQ(status.state, FrameState::Partial);
    EXPECT_EQ(status.reason, "cannot be read: Permission denied");
}

TEST(FrameResume, TiledAndMipMappedFramesAreReadInFull) {
    const TempDir dir;
    const std::string path = dir.file("tiled.exr");
    writeTiledExr(path, true);
    ASSERT_GT(partsAndLevels(path).second, 3);  // the levels loop really has levels to visit
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Complete) << inspectExistingFrame(path, kKey).reason;
    // The last tile is in the smallest level: a check of the top level only would pass.
    truncateTo(path, fs::file_size(path) - 1);
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Partial);

    writeTiledExr(path, false);
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Complete);
    truncateTo(path, fs::file_size(path) / 2);
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Partial);
}

TEST(FrameResume, EveryPartOfAMultiPartFileIsRead) {
    const TempDir dir;
    const std::string path = dir.file("parts.exr");
    {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out && out->supports("multiimage"));
        OIIO::ImageSpec specs[2] = {OIIO::ImageSpec(32, 16, 3, OIIO::TypeDesc::FLOAT),
                                    OIIO::ImageSpec(32, 16, 1, OIIO::TypeDesc::FLOAT)};
        specs[1].channelnames = {"Z"};
        for (OIIO::ImageSpec& spec : specs) {
            spec.attribute(kRenderKeyAttribute, kKey);
            spec.attribute("compression", "none");
        }
        ASSERT_TRUE(out->open(path, 2, specs)) << out->geterror();
        std::vector<float> pixels(32 * 16 * 3, 0.5f);
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
        ASSERT_TRUE(out->open(path, specs[1], OIIO::ImageOutput::AppendSubimage)) << out->geterror();
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
        ASSERT_TRUE(out->close());
    }
    ASSERT_EQ(partsAndLevels(path).first, 2);
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Complete);
    truncateTo(path, fs::file_size(path) - 1);  // the second part's last line
    EXPECT_EQ(inspectExistingFrame(path, kKey).state, FrameState::Partial);
}

TEST(FrameResume, StateNames) {
    EXPECT_STREQ(frameStateName(FrameState::Missing), "missing");
    EXPECT_STREQ(frameStateName(FrameState::Complete), "complete");
    EXPECT_STREQ(frameStateName(FrameState::Partial), "partial");
    EXPECT_STREQ(frameStateName(FrameState::Stale), "stale");
}

// The target of `fileName` when it is an atomic writer's temporary.
std::optional<std::string> targetOf(std::string_view fileName) {
    const std::optional<AtomicTemporaryName> name = parseAtomicTemporaryName(fileName);
    return name ? std::optional<std::string>(name->target) : std::nullopt;
}

TEST(FrameResume, AtomicTemporaryNamesGiveTheirTarget) {
    EXPECT_EQ(targetOf(".shot.0001.exr.123-4.tmp"), "shot.0001.exr");
    EXPECT_EQ(targetOf(".x.1-0.tmp"), "x");
    EXPECT_EQ(targetOf("shot.0001.exr.123-4.tmp"), std::nullopt);   // not hidden
    EXPECT_EQ(targetOf(".shot.0001.exr.123.tmp"), std::nullopt);    // no counter
    EXPECT_EQ(targetOf(".shot.0001.exr.12a-4.tmp"), std::nullopt);  // pid not decimal
    EXPECT_EQ(targetOf(".shot.0001.exr.12-.tmp"), std::nullopt);
    EXPECT_EQ(targetOf(".shot.0001.exr.123-4.tmp~"), std::nullopt);
    EXPECT_EQ(targetOf("..1-2.tmp"), std::nullopt);  // no target name
    EXPECT_EQ(targetOf(".1-2.tmp"), std::nullopt);
    EXPECT_EQ(targetOf(".tmp"), std::nullopt);
}

TEST(FrameResume, AtomicTemporaryNamesGiveTheirWritersMachineAndPid) {
    const std::optional<AtomicTemporaryName> name = parseAtomicTemporaryName(".shot.0001.exr.0badcafe-4242-7.tmp");
    ASSERT_TRUE(name);
    EXPECT_EQ(name->target, "shot.0001.exr");
    EXPECT_EQ(name->machine, "0badcafe");
    EXPECT_EQ(name->pid, 4242);
    const std::optional<AtomicTemporaryName> older = parseAtomicTemporaryName(".shot.0001.exr.4242-7.tmp");
    ASSERT_TRUE(older);
    EXPECT_EQ(older->machine, "");
    EXPECT_EQ(older->pid, 4242);
    EXPECT_EQ(parseAtomicTemporaryName(".shot.0001.exr.0BADCAFE-4242-7.tmp"), std::nullopt);  // not lower-case hex
    EXPECT_EQ(parseAtomicTemporaryName(".shot.0001.exr.badcafe-4242-7.tmp"), std::nullopt);   // 7 digits
    EXPECT_EQ(parseAtomicTemporaryName(".shot.0001.exr.0badcafe-4242-7-1.tmp"), std::nullopt);
}

TEST(FrameResume, AtomicFileTemporariesAreRecognisedAndNeverComplete) {
    // A live AtomicFile is exactly what a killed writer leaves: this ties the naming here to the
    // writer's, so a change there fails this test.
    const TempDir dir;
    const OutputPattern pattern = OutputPattern::parse(dir.file("shot.####.exr"));
    writeFrame(dir.file("complete.exr"), withKey(kKey));
    const std::vector<char> bytes = readBytes(dir.file("complete.exr"));

    AtomicFile writer(pattern.framePath(7));
    writer.write(bytes.data(), bytes.size());  // a whole, valid frame, just never committed
    const fs::path temporary = writer.temporaryPath();
    ASSERT_TRUE(fs::exists(temporary));
    const std::optional<AtomicTemporaryName> name = parseAtomicTemporaryName(temporary.filename().string());
    ASSERT_TRUE(name);
    EXPECT_EQ(name->target, "shot.0007.exr");
    EXPECT_EQ(name->machine, thisMachineToken());
    EXPECT_EQ(name->pid, ::getpid());
    EXPECT_EQ(leftoverTemporaries(pattern), std::vector<fs::path>{temporary});
    EXPECT_EQ(inspectExistingFrame(pattern.framePath(7), kKey).state, FrameState::Missing);
}

TEST(FrameResume, LeftoversAreTheTemporariesOfThePatternsFramesOnly) {
    const TempDir dir;
    const auto touch = [&](const std::string& name) { std::ofstream(dir.file(name)) << "x"; };
    touch(".shot.0001.exr.10-0.tmp");
    touch(".shot.12345.exr.10-1.tmp");
    touch(".shot.-007.exr.99-3.tmp");
    touch(".shot.001.exr.10-2.tmp");    // not a name the pattern gives
    touch(".other.0001.exr.10-0.tmp");  // another sequence
    touch(".shot.0003.png.5-0.tmp");    // the preview's, not the EXR's
    touch("shot.0002.exr");             // a frame
    touch(".shot.0004.exr.tmp");        // not the writer's form
    fs::create_directory(dir.file(".shot.0005.exr.1-1.tmp"));
    const fs::path folder = dir.path();
    const std::vector<fs::path> expected = {folder / ".shot.-007.exr.99-3.tmp", folder / ".shot.0001.exr.10-0.tmp",
                                            folder / ".shot.12345.exr.10-1.tmp"};
    EXPECT_EQ(leftoverTemporaries(OutputPattern::parse(dir.file("shot.####.exr"))), expected);
    EXPECT_EQ(leftoverTemporaries(OutputPattern::parse(dir.file("shot.####.png"))),
              std::vector<fs::path>{folder / ".shot.0003.png.5-0.tmp"});
    // Without a placeholder the one file name is matched.
    touch(".still.exr.1-0.tmp");
    EXPECT_EQ(leftoverTemporaries(OutputPattern::parse(dir.file("still.exr"))),
              std::vector<fs::path>{folder / ".still.exr.1-0.tmp"});
}

TEST(FrameResume, LeftoversOfABarePatternAreInTheCurrentFolder) {
    const TempDir dir;
    std::ofstream(dir.file(".f.0001.exr.1-0.tmp")) << "x";
    const fs::path previous = fs::current_path();
    fs::current_path(dir.path());
    const std::vector<fs::path> leftovers = leftoverTemporaries(OutputPattern::parse("f.####.exr"));
    fs::current_path(previous);
    EXPECT_EQ(leftovers, std::vector<fs::path>{".f.0001.exr.1-0.tmp"});
}

TEST(FrameResume, MissingFolderHasNoLeftovers) {
    const TempDir dir;
    EXPECT_TRUE(leftoverTemporaries(OutputPattern::parse(dir.file("no/such/folder/shot.####.exr"))).empty());
}

TEST(FrameResume, UnlistableFolderIsAnIoError) {
    if (::geteuid() == 0) GTEST_SKIP() << "root lists any folder";
    const TempDir dir;
    fs::create_directory(dir.file("locked"));
    fs::permissions(dir.file("locked"), fs::perms::none);
    try {
        leftoverTemporaries(OutputPattern::parse(dir.file("locked/shot.####.exr")));
        ADD_FAILURE() << "expected an IoError";
    } catch (const IoError& e) {
        EXPECT_TRUE(std::string(e.what()).starts_with(dir.file("locked") + ": cannot list the folder: ")) << e.what();
    }
    fs::permissions(dir.file("locked"), fs::perms::owner_all);
}

}  // namespace
}  // namespace versor
