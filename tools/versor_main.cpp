// `versor`: the command-line front end. Parses arguments, dispatches to a subcommand, and turns
// a versor::Error into a message on stderr and an exit code (0 ok, 1 failure, 2 usage). A
// subcommand may define its own exit codes (compare follows idiff's).
#include <fmt/core.h>
#include <malloc.h>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "renderer/core/command_line.h"
#include "renderer/core/error.h"
#include "renderer/core/exception_message.h"
#include "renderer/core/usage_error.h"
#include "renderer/core/version.h"
#include "renderer/geometry/obj_error.h"
#include "renderer/scene/scene_error.h"
#include "tools/batch_command.h"
#include "tools/command_line_errors.h"
#include "tools/compare_command.h"
#include "tools/denoise_command.h"
#include "tools/farm_command.h"
#include "tools/inspect_command.h"
#include "tools/render_command.h"
#include "tools/turntable_command.h"

int main(int argc, char** argv) {
    // Every frame allocates and frees the same few-MiB buffers (the film, the image, the EXR
    // encoder's). By default glibc hands blocks that large back to the kernel on free, and the
    // next frame faults every page in again (hundreds of faults a frame, benchmarks/README.md),
    // each costly in a virtual machine, all before the tiles start. Kept in the heap, they are
    // reused.
    // The price: up to the trim threshold of freed memory stays in the process between frames
    // (and after a scene load's temporaries are freed); blocks above 256 MiB are still returned.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    versor::recordCommandLine(argc, argv);
    CLI::App app{"Versor: an offline path tracer for animated orientations.", "versor"};
    app.set_version_flag("--version", std::string("versor ") + versor::kVersion);
    app.require_subcommand(0, 1);

    versor::tools::RenderCommand render;
    CLI::App* renderApp = render.attach(app);
    versor::tools::InspectCommand inspect;
    CLI::App* inspectApp = inspect.attach(app);
    versor::tools::TurntableCommand turntable;
    CLI::App* turntableApp = turntable.attach(app);
    versor::tools::BatchCommand batch;
    CLI::App* batchApp = batch.attach(app);
    versor::tools::CompareCommand compare;
    CLI::App* compareApp = compare.attach(app);
    versor::tools::FarmCommand farm;
    CLI::App* farmApp = farm.attach(app);
    versor::tools::DenoiseCommand denoise;
    CLI::App* denoiseApp = denoise.attach(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return versor::tools::reportCommandLineError(app, e);
    }
    try {
        if (renderApp->parsed()) return render.run();
        if (inspectApp->parsed()) return inspect.run();
        if (turntableApp->parsed()) return turntable.run();
        if (batchApp->parsed()) return batch.run();
        if (compareApp->parsed()) return compare.run();
        if (farmApp->parsed()) return farm.run();
        if (denoiseApp->parsed()) return denoise.run();
        fmt::print(stderr, "{}", app.help());
        return 2;
    } catch (const versor::SceneError& e) {
        // Already "file:line:col: error: ..." with the source line; print it as it is.
        fmt::print(stderr, "{}\n", e.what());
        return 1;
    } catch (const versor::ObjError& e) {
        // The same compiler style, for a mesh named on the command line (the turntable's model).
        fmt::print(stderr, "{}\n", e.what());
        return 1;
    } catch (const versor::UsageError& e) {
        return versor::tools::reportUsageError(app, e.what());
    } catch (const versor::Error& e) {
        fmt::print(stderr, "versor: error: {}\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        // Nothing but versor::Error should get here; if something does, it is still a message
        // and exit 1, never std::terminate and a core dump (and unwinding removes what the
        // command made, as it does for an Error).
        fmt::print(stderr, "versor: error: {}\n", versor::describeException(e));
        return 1;
    }
}
