// The denoiser's parameters (renderer/denoise/nfor_denoiser.h), ours and fixed: a scene or a
// command line does not tune them. The defaults were chosen on benchmarks/denoise_quality.sh's
// scenes, trading error against time (benchmarks/README.md has the figures).
#pragma once

namespace versor {

struct DenoiseSettings {
    /// Each regression fits the pixels within this many pixels of its centre (a 15 x 15 window;
    /// NFOR's is 19 x 19).
    int windowRadius = 7;
    /// Two pixels are compared by the colours of the patches of this radius around them
    /// (7 x 7, NFOR's).
    int patchRadius = 3;
    /// A regression is centred on every stride-th pixel of every stride-th row, and each of its
    /// fits is given to every pixel of its window; NFOR centres one on every pixel, nine times
    /// the work for a stride of 3.
    int centreStride = 3;
    /// Threads to use; 0 for all of the machine's.
    int threads = 0;
};

}  // namespace versor
