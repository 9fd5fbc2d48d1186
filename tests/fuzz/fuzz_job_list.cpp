// Fuzz target: the batch job-file parser (renderer/batch/job_list.h), from the text to the jobs
// with their overrides, or a versor::Error naming the line. The input's relative paths resolve
// against the private folder, which holds one scene, a.json, so lines naming it (or a glob
// matching it) get past the existence check. Inputs with '/' or ".." are skipped: they could
// name and list folders outside the private one.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "renderer/batch/job_list.h"
#include "renderer/core/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    versor::fuzz::writeInput("a.json", "{}\n");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = versor::fuzz::asText(data, size);
    if (text.find('/') != std::string_view::npos || text.find("..") != std::string_view::npos) return 0;
    versor::fuzz::SilentWarningSink sink;
    const versor::ScopedWarningSink scope(sink);
    try {
        versor::parseJobList(text, "jobs.txt", versor::fuzz::privateFolder());
    } catch (const versor::Error&) {}
    return 0;
}
