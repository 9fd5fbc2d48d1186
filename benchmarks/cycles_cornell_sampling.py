# The benchmark Cornell box in Cycles (/work/shared/bench/cycles_cornell.py) with the two sampling
# settings that script does not offer, for benchmarks/cycles_time_to_error.sh: Cycles' adaptive
# sampling (the shared script turns it off) and the seed (a converged reference must not share
# its samples with the renders measured against it). The shared script is run unchanged: its own
# options pass through, and these are read from the same argument list (it ignores options it
# does not know).
#
#   blender -b --factory-startup -noaudio -P benchmarks/cycles_cornell_sampling.py -- \
#       --adaptive-threshold 0.01 --res 256 --spp 4096 --no-clamp --threads 2 --out cycles.exr
#
# The shared script sets its render settings and renders in one go, so these are applied from a
# render_pre handler, which Blender runs before Cycles reads the scene. The handler is registered
# before the shared script's timing handler, so Cycles' render-only seconds
# (BENCH ... render_handler_s=) do not include it.
import argparse
import runpy
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
parser = argparse.ArgumentParser()
parser.add_argument("--adaptive-threshold", type=float,
                    help="turn adaptive sampling on with this noise threshold (Blender's default: 0.01)")
parser.add_argument("--adaptive-min-samples", type=int, default=0,
                    help="the fewest samples a pixel takes (Blender's default: 0, chosen by Cycles)")
parser.add_argument("--seed", type=int, default=0, help="Cycles' seed (Blender's default: 0)")
parser.add_argument("--cornell-script", default="/work/shared/bench/cycles_cornell.py")
args, _unknown = parser.parse_known_args(argv)
if args.adaptive_threshold is not None and not args.adaptive_threshold > 0:
    sys.exit("cycles_cornell_sampling.py: --adaptive-threshold must be above 0, found %g" % args.adaptive_threshold)
if args.adaptive_min_samples < 0:
    sys.exit("cycles_cornell_sampling.py: --adaptive-min-samples must be 0 or more, found %d"
             % args.adaptive_min_samples)


def apply_sampling(scene, *_):
    cycles = scene.cycles
    cycles.seed = args.seed
    if args.adaptive_threshold is not None:
        cycles.use_adaptive_sampling = True
        cycles.adaptive_threshold = args.adaptive_threshold
        cycles.adaptive_min_samples = args.adaptive_min_samples
    print("BENCH seed=%d adaptive=%s adaptive_threshold=%g adaptive_min_samples=%d max_samples=%d"
          " clamp_direct=%g clamp_indirect=%g"
          % (cycles.seed, cycles.use_adaptive_sampling, cycles.adaptive_threshold, cycles.adaptive_min_samples,
             cycles.samples, cycles.sample_clamp_direct, cycles.sample_clamp_indirect), flush=True)


bpy.app.handlers.render_pre.append(apply_sampling)
runpy.run_path(args.cornell_script, run_name="__main__")
