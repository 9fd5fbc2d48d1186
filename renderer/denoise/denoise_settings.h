// The denoiser's parameters (renderer/denoise/nfor_denoiser.h), ours and fixed: a scene or a
// command line does not tune them. The defaults were chosen on the Cornell box at 256x256 and
// 16 spp against a 4096-spp reference, trading error against time (benchmarks/README.md,
// "Denoising", has the figures).
#pragma once

namespace versor {

struct DenoiseSettings {
    /// Each regression fits the pixels within this many pixels of its centre (a 17 x 17 window;
    /// NFOR's is 19 x 19).
    int windowRadius = 8;
    /// Two pixels are compared by the colours of the patches of this radius around them (5 x 5;
    /// NFOR's 7 x 7 was both slower and no better here).
    int patchRadius = 2;
    /// A regression is centred on every stride-th pixel of every stride-th row, and each of its
    /// fits is given to every pixel of its window; NFOR centres one on every pixel, sixteen
    /// times the regressions.
    int centreStride = 4;
    /// Threads to use; 0 for all of the machine's.
    int threads = 0;
};

}  // namespace versor
