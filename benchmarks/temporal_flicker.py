"""Flicker and error of a turntable sequence against its converged render (temporal_flicker.sh).

For each pair of consecutive frames (t - 1, t), every pixel p of frame t is followed to the pixel q
of frame t - 1 that shows the same surface point, by the converged sequence's motion AOV (motion.X/Y
at t; kept only where the way back, motionNext.X/Y at t - 1, returns within a pixel, so occlusions
and edges are left out). The frame-to-frame difference d = I_t(p) - I_(t-1)(q) of a sequence is
then compared with the converged sequence's: the flicker of a sequence is the mean over those
pixels, the three channels and the frames of (d - d_ref)^2 / (ref_t(p)^2 + 0.01), a relative MSE of
the motion-compensated differences (the converged sequence's own change, a highlight moving, is
subtracted, so only what the noise or the denoiser adds is counted). Also prints the median of
the per-pixel values (what most of the picture does; the mean is the energy, which a few pixels
along moving edges can hold most of), the share of the energy in the top 1% of pixels, and each
sequence's mean relMSE (versor compare's definition) against the converged frames.

usage: temporal_flicker.py REFERENCE_PATTERN NAME=PATTERN:CHANNELS ...
  patterns hold %04d for the frame number; CHANNELS is the colour layer (e.g. R,G,B or
  noisy.R,noisy.G,noisy.B); frames are numbered from 1 to --frames N (default 48)
"""

import sys

import numpy as np
import OpenImageIO as oiio

EPSILON = 1e-2


def read(path, channels):
    image = oiio.ImageBuf(path)
    if image.has_error:
        raise SystemExit(f"temporal_flicker.py: cannot read {path}: {image.geterror()}")
    names = list(image.spec().channelnames)
    pixels = image.get_pixels(oiio.FLOAT)
    missing = [c for c in channels if c not in names]
    if missing:
        raise SystemExit(f"temporal_flicker.py: {path} has no {', '.join(missing)} channel")
    return np.stack([pixels[:, :, names.index(c)] for c in channels], axis=-1)


def correspondences(motion_here, motion_next_there):
    """For every pixel of frame t, the flat index of its pixel in frame t - 1, or -1."""
    height, width = motion_here.shape[:2]
    ys, xs = np.mgrid[0:height, 0:width]
    tx = xs + 0.5 + motion_here[:, :, 0]
    ty = ys + 0.5 + motion_here[:, :, 1]
    inside = (tx >= 0) & (tx < width) & (ty >= 0) & (ty < height)
    qx = np.clip(tx.astype(int), 0, width - 1)
    qy = np.clip(ty.astype(int), 0, height - 1)
    back = motion_next_there[qy, qx]
    rx = qx + 0.5 + back[:, :, 0] - (xs + 0.5)
    ry = qy + 0.5 + back[:, :, 1] - (ys + 0.5)
    valid = inside & (rx * rx + ry * ry <= 1.0)
    return np.where(valid, qy * width + qx, -1)


def main(argv):
    frames = 48
    if len(argv) > 2 and argv[1] == "--frames":
        frames = int(argv[2])
        argv = [argv[0]] + argv[3:]
    if len(argv) < 3:
        raise SystemExit(__doc__)
    reference = argv[1]
    sequences = []
    for spec in argv[2:]:
        name, rest = spec.split("=", 1)
        pattern, channels = rest.rsplit(":", 1)
        sequences.append((name, pattern, channels.split(",")))
    rgb = ["noisy.R", "noisy.G", "noisy.B"]
    ref = [read(reference % f, rgb) for f in range(1, frames + 1)]
    motion = [read(reference % f, ["motion.X", "motion.Y"]) for f in range(1, frames + 1)]
    motion_next = [read(reference % f, ["motionNext.X", "motionNext.Y"]) for f in range(1, frames + 1)]
    pairs = [correspondences(motion[t], motion_next[t - 1]) for t in range(1, frames)]
    covered = np.mean([np.mean(p >= 0) for p in pairs])
    print(f"pixels followed from frame to frame: {100 * covered:.1f}%")
    print(f"{'sequence':<22} {'flicker':>10} {'median':>10} {'top 1%':>8} {'relMSE':>10}")
    for name, pattern, channels in sequences:
        images = [read(pattern % f, channels) for f in range(1, frames + 1)]
        flicker = []
        for t in range(1, frames):
            to = pairs[t - 1].ravel()
            valid = to >= 0
            here = images[t].reshape(-1, 3)[valid]
            there = images[t - 1].reshape(-1, 3)[to[valid]]
            ref_here = ref[t].reshape(-1, 3)[valid]
            ref_there = ref[t - 1].reshape(-1, 3)[to[valid]]
            excess = (here - there) - (ref_here - ref_there)
            flicker.append(np.mean(excess * excess / (ref_here * ref_here + EPSILON), axis=1))
        rel_mse = np.mean([np.mean((i - r) ** 2 / (r * r + EPSILON)) for i, r in zip(images, ref)])
        flicker = np.sort(np.concatenate(flicker))
        total = np.sum(flicker)
        top = np.sum(flicker[-max(1, flicker.size // 100):]) / total if total > 0 else 0.0
        print(f"{name:<22} {np.mean(flicker):>10.3e} {np.median(flicker):>10.3e} {100 * top:>7.0f}% {rel_mse:>10.3e}")


if __name__ == "__main__":
    main(sys.argv)
