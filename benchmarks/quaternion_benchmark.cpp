// Times the rotation library against Imath's Quat on the same precomputed random inputs:
// slerp (shortest arc), quaternion to 3x3 matrix, and rotating a vector (the fast form, plus
// the literal sandwich for reference). After the usual Google Benchmark table it prints, per
// operation, versor_time / imath_time: below 1 means Versor is faster. See README.md.
// Own flags: --rounds=N (default 7), --seconds=S per benchmark and round (default 0.1).
#include <Imath/ImathQuat.h>
#include <Imath/ImathVec.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/math/quaternion.h"
#include "renderer/math/quaternion_interpolation.h"
#include "renderer/math/rotation_matrix.h"

namespace {

using versor::Quaternion;
using versor::Vec3;

// A few thousand of each: enough to defeat branch prediction on the inputs, small enough
// (a few hundred KB) to stay in cache, so arithmetic is what is timed.
constexpr std::size_t kCount = 4096;

struct Inputs {
    std::vector<Quaternion> a, b;
    std::vector<double> t;
    std::vector<Vec3> v;
    std::vector<Imath::Quatd> imathA, imathB;
    std::vector<Imath::V3d> imathV;
};

Inputs makeInputs() {
    std::mt19937_64 engine(20240229);
    const auto uniform = [&] { return static_cast<double>(engine() >> 11) * 0x1p-53; };
    // Uniform on SO(3) (Shoemake).
    const auto rotation = [&] {
        const double u = uniform(), p = 2 * std::numbers::pi * uniform(), q = 2 * std::numbers::pi * uniform();
        return Quaternion{std::sqrt(1 - u) * std::sin(p), std::sqrt(1 - u) * std::cos(p), std::sqrt(u) * std::sin(q),
                          std::sqrt(u) * std::cos(q)};
    };
    Inputs in;
    for (std::size_t i = 0; i < kCount; ++i) {
        in.a.push_back(rotation());
        in.b.push_back(rotation());
        in.t.push_back(uniform());
        in.v.push_back({2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1});
        in.imathA.emplace_back(in.a.back().w, in.a.back().x, in.a.back().y, in.a.back().z);
        in.imathB.emplace_back(in.b.back().w, in.b.back().x, in.b.back().y, in.b.back().z);
        in.imathV.emplace_back(in.v.back().x, in.v.back().y, in.v.back().z);
    }
    return in;
}

const Inputs& inputs() {
    static const Inputs in = makeInputs();
    return in;
}

template <typename Operation>
void timeOverInputs(benchmark::State& state, Operation operation) {
    for (auto _ : state)
        for (std::size_t i = 0; i < kCount; ++i) benchmark::DoNotOptimize(operation(i));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kCount));
}

// The console table as usual, and the best (smallest) CPU time of each benchmark over all its
// runs (rounds and repetitions): on a shared machine other work only ever makes a run slower.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
            const double time = run.GetAdjustedCPUTime();
            const auto [it, inserted] = m_best.try_emplace(run.run_name.function_name, time);
            if (!inserted) it->second = std::min(it->second, time);
        }
        ConsoleReporter::ReportRuns(runs);
    }

    /// versor_time / imath_time of an operation, or NaN if either was filtered out.
    double ratio(const std::string& operation) const {
        const auto versor = m_best.find(operation + "/versor"), imath = m_best.find(operation + "/imath");
        if (versor == m_best.end() || imath == m_best.end()) return std::nan("");
        return versor->second / imath->second;
    }

    void printRatios(const std::vector<std::string>& operations) const {
        std::printf("\nversor_time / imath_time (best CPU time over the rounds; < 1 means Versor is faster):\n");
        for (const std::string& op : operations) std::printf("  %-28s %.3f\n", op.c_str(), ratio(op));
    }

private:
    std::map<std::string, double> m_best;
};

// Registers every benchmark once per round, so that the rounds of Versor and Imath interleave
// in time and a burst of load from elsewhere hits both alike.
void registerRound(const Inputs& in, double minTime) {
    const auto add = [&](const char* name, auto operation) {
        benchmark::RegisterBenchmark(name, [operation](benchmark::State& s) {
            timeOverInputs(s, operation);
        })->MinTime(minTime);
    };
    add("slerp/versor", [&in](std::size_t i) { return versor::slerp(in.a[i], in.b[i], in.t[i]); });
    add("slerp/imath", [&in](std::size_t i) { return Imath::slerpShortestArc(in.imathA[i], in.imathB[i], in.t[i]); });
    add("toMatrix/versor", [&in](std::size_t i) { return versor::toMat3(in.a[i]); });
    add("toMatrix/imath", [&in](std::size_t i) { return in.imathA[i].toMatrix33(); });
    add("rotateVector/versor", [&in](std::size_t i) { return versor::rotate(in.a[i], in.v[i]); });
    // Imath's fast form, v * q (its rotateVector() is the literal sandwich, timed below).
    add("rotateVector/imath", [&in](std::size_t i) { return in.imathV[i] * in.imathA[i]; });
    add("rotateBySandwich/versor", [&in](std::size_t i) { return versor::rotateBySandwich(in.a[i], in.v[i]); });
    add("rotateBySandwich/imath", [&in](std::size_t i) { return in.imathA[i].rotateVector(in.imathV[i]); });
}

// Takes --rounds=N (default 7) and --seconds=S, the minimum time of one benchmark in one round
// (default 0.1), out of argv; the rest goes to Google Benchmark.
void takeOwnFlags(int& argc, char** argv, int& rounds, double& seconds) {
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg.starts_with("--rounds="))
            rounds = std::max(1, std::atoi(argv[i] + 9));
        else if (arg.starts_with("--seconds="))
            seconds = std::max(0.001, std::atof(argv[i] + 10));
        else
            argv[kept++] = argv[i];
    }
    argc = kept;
}

}  // namespace

int main(int argc, char** argv) {
    int rounds = 7;
    double seconds = 0.1;
    takeOwnFlags(argc, argv, rounds, seconds);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    if (std::string_view(VERSOR_BUILD_TYPE) != "Release")
        std::fprintf(stderr, "warning: built as '%s', not Release: the timings mean little\n", VERSOR_BUILD_TYPE);

    const Inputs& in = inputs();
    for (int round = 0; round < rounds; ++round) registerRound(in, seconds);

    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatios({"slerp", "toMatrix", "rotateVector"});
    std::printf("  %-28s %.3f   (the literal q v q^-1 for any non-zero q; a reference, not a target)\n",
                "rotateBySandwich", reporter.ratio("rotateBySandwich"));
    benchmark::Shutdown();
    return 0;
}
