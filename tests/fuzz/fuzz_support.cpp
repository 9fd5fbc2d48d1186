// fuzz_support.h: the private folder and the input files in it.
#include "tests/fuzz/fuzz_support.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace versor::fuzz {
namespace {

std::filesystem::path makeFolder() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/versor-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create the fuzzer's temporary folder " + pattern);
    return pattern;
}

// Removed at exit; a crash leaves it behind (libFuzzer keeps the reproducer elsewhere).
struct Folder {
    std::filesystem::path path = makeFolder();
    ~Folder() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

}  // namespace

const std::filesystem::path& privateFolder() {
    static const Folder folder;
    return folder.path;
}

std::filesystem::path writeInput(const std::string& name, std::string_view bytes) {
    const std::filesystem::path path = privateFolder() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out.flush()) throw std::runtime_error("cannot write the fuzz input " + path.string());
    return path;
}

}  // namespace versor::fuzz
