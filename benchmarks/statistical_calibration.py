#!/usr/bin/env python3
"""Calibration of `versor compare --statistical` on real renders (a benchmark, not a test).

Renders same-scene, different-seed pairs of three scenes (the Cornell box: diffuse; the still
life: glass and metal; the knot under the sky: environment light) at sizes 32x32 to 256x256,
tests of 4 to 64 spp against references of 64 to 1024 spp (every reference at least the test's
spp, as the test requires), and reports how often the comparison calls them different at the
nominal false-alarm levels 0.05 and 1e-3 (--false-alarm), with exact binomial (Clopper-Pearson)
95% intervals. Then its power: the share of renders that fail when the scene changed by a light
2% and 5% brighter, an object moved 0.5, 1 and 2 pixels sideways, an albedo 0.05 lower.

References are rendered once and reused by many tests; renders are kept in the work folder, so
a second run only compares. Usage:
    python3 benchmarks/statistical_calibration.py [--build build] [--work /tmp/versor-calibration]
Figures and the command in benchmarks/README.md ("statistical_calibration.py").
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (scene file, object to move, light to scale: material name or "environment", albedo material)
SCENES = {
    "cornell": ("cornell-box.json", "tall box", "light", "white"),
    "still-life": ("still-life.json", "gold ball", "lamp", "floor"),
    "sky": ("obj-under-sky.json", "knot", "environment", "ground"),
}

# Same-scene pairs: size -> (reference spp list, test spp list, seeds per test spp).
FALSE_ALARM_PLAN = {
    32: ([64, 256, 1024], [4, 16, 64], 10),
    64: ([256, 1024], [4, 16, 64], 6),
    128: ([256], [4, 16], 3),
    256: ([64], [4, 16], 2),
}
POWER_SIZE, POWER_TEST_SPP, POWER_REFERENCE_SPP, POWER_SEEDS = 64, 16, 1024, 4
LEVELS = (0.05, 1e-3)


def absolute_paths(scene, folder):
    """Relative mesh, texture and environment paths of a scene made absolute."""
    def fix(holder, key):
        if key in holder and not os.path.isabs(holder[key]):
            holder[key] = os.path.normpath(os.path.join(folder, holder[key]))
    for obj in scene.get("objects", []):
        fix(obj, "mesh")
    for material in scene.get("materials", {}).values():
        fix(material, "albedo_texture")
    if "environment" in scene:
        fix(scene["environment"], "map")


def units_per_pixel(scene, obj, size):
    """World units one pixel spans at the object's depth."""
    cam = scene["camera"]
    eye, target = cam["position"], cam.get("look_at", [0, 0, -1])
    view = [t - e for t, e in zip(target, eye)]
    norm = math.sqrt(sum(v * v for v in view))
    where = obj.get("translation", [0, 0, 0])
    depth = sum((w - e) * v / norm for w, e, v in zip(where, eye, view))
    return 2 * depth * math.tan(math.radians(cam.get("fov", 40)) / 2) / size


def variant(name, change):
    """The scene `name` with a variance AOV and `change` (None, ("light", gain), ("move", pixels),
    ("albedo", delta)) applied; returns the JSON text."""
    file, moved, light, albedo = SCENES[name]
    with open(os.path.join(ROOT, "scenes", file)) as f:
        scene = json.load(f)
    absolute_paths(scene, os.path.join(ROOT, "scenes"))
    scene["output"] = {"path": "unused.exr", "aovs": ["variance"]}
    if change:
        kind, amount = change
        if kind == "light":
            if light == "environment":
                scene["environment"]["intensity"] = scene["environment"].get("intensity", 1.0) * amount
            else:
                scene["materials"][light]["radiance"] = [v * amount for v in scene["materials"][light]["radiance"]]
        elif kind == "move":
            obj = next(o for o in scene["objects"] if o.get("name") == moved)
            step = amount * units_per_pixel(scene, obj, POWER_SIZE)
            t = obj.get("translation", [0, 0, 0])
            obj["translation"] = [t[0] + step, t[1], t[2]]
        elif kind == "albedo":
            m = scene["materials"][albedo]
            m["albedo"] = [max(0.0, v - amount) for v in m.get("albedo", [0.8, 0.8, 0.8])]
    return json.dumps(scene, indent=1)


class Runner:
    def __init__(self, versor, work):
        self.versor, self.work = versor, work
        self.render_seconds = 0.0
        os.makedirs(work, exist_ok=True)

    def scene_file(self, name, change):
        tag = name if not change else f"{name}-{change[0]}{change[1]:g}"
        path = os.path.join(self.work, tag + ".json")
        text = variant(name, change)
        if not os.path.exists(path) or open(path).read() != text:
            with open(path, "w") as f:
                f.write(text)
        return path, tag

    def render(self, name, change, size, spp, seed):
        scene, tag = self.scene_file(name, change)
        out = os.path.join(self.work, f"{tag}-{size}-{spp}spp-s{seed}.exr")
        if not os.path.exists(out):
            start = time.time()
            subprocess.run([self.versor, "render", scene, "--spp", str(spp), "--resolution", f"{size}x{size}",
                            "--seed", str(seed), "--threads", "2", "-q", "-o", out], check=True)
            self.render_seconds += time.time() - start
        return out

    def compare_all(self, pairs, level):
        """Compares many (label, test, reference) pairs in one run (the command's start-up, most of
        which is loading OpenImageIO's plugins, is then paid once): hard links in two folders,
        matched by name. Returns, per label, the exit status and the failing rules."""
        folder = os.path.join(self.work, "pairs")
        subprocess.run(["rm", "-rf", folder], check=True)
        for side in ("test", "reference"):
            os.makedirs(os.path.join(folder, side))
        for label, test, reference in pairs:
            os.link(test, os.path.join(folder, "test", label + "-pair.exr"))
            os.link(reference, os.path.join(folder, "reference", label + "-pair.exr"))
        run = subprocess.run([self.versor, "compare", os.path.join(folder, "test"), os.path.join(folder, "reference"),
                              "--statistical", "--false-alarm", str(level), "--json"], capture_output=True, text=True)
        results = {}
        for pair in json.loads(run.stdout)["pairs"]:
            rules = sorted({f["metric"] for s in pair.get("channel_sets", []) for f in s["findings"]
                            if f["verdict"] == "failure"})
            if pair.get("error"):
                rules.append("error: " + pair["error"])
            results[pair["label"][:-len("-pair.exr")]] = (pair["exit_code"], rules)
        return results


def binomial_tail_at_least(k, n, p):
    if k <= 0:
        return 1.0
    return sum(math.exp(math.lgamma(n + 1) - math.lgamma(j + 1) - math.lgamma(n - j + 1) + j * math.log(p) +
                        (n - j) * math.log1p(-p)) for j in range(k, n + 1)) if 0 < p < 1 else float(p >= 1)


def clopper_pearson(k, n, confidence=0.95):
    """The exact two-sided interval of a binomial proportion, by bisection on the tails."""
    tail = (1 - confidence) / 2

    def solve(predicate):
        low, high = 0.0, 1.0
        for _ in range(60):
            mid = (low + high) / 2
            low, high = (mid, high) if predicate(mid) else (low, mid)
        return (low + high) / 2
    lower = 0.0 if k == 0 else solve(lambda p: binomial_tail_at_least(k, n, p) < tail)
    upper = 1.0 if k == n else solve(lambda p: 1 - binomial_tail_at_least(k + 1, n, p) > tail)
    return lower, upper


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--work", default="/tmp/versor-calibration")
    args = parser.parse_args()
    runner = Runner(os.path.join(args.build, "bin", "versor"), args.work)
    started = time.time()

    # False alarms: every (scene, size, reference spp, test spp, seed) with reference >= test.
    same = []   # (label, test, reference, groups)
    for name in SCENES:
        for size, (reference_spps, test_spps, seeds) in FALSE_ALARM_PLAN.items():
            for reference_spp in reference_spps:
                reference = runner.render(name, None, size, reference_spp, 100000 + reference_spp)
                for test_spp in test_spps:
                    if test_spp > reference_spp:
                        continue
                    for seed in range(1, seeds + 1):
                        # Each reference gets its own test renders, so no two pairs share an image.
                        test = runner.render(name, None, size, test_spp, seed + 100 * reference_spp)
                        same.append((f"{name}-{size}-r{reference_spp}-t{test_spp}-s{seed}", test, reference,
                                     ("all", name, f"{size}x{size}", f"{test_spp} spp test",
                                      f"reference {reference_spp} spp")))
    alarms = defaultdict(lambda: [0, 0])   # (group, level) -> [failures, pairs]
    rules_seen = defaultdict(int)
    for level in LEVELS:
        results = runner.compare_all([(label, test, reference) for label, test, reference, _ in same], level)
        for label, _, _, groups in same:
            code, rules = results[label]
            for group in groups:
                alarms[(group, level)][0] += code != 0
                alarms[(group, level)][1] += 1
            for rule in rules:
                rules_seen[(level, rule)] += 1

    # Power: changed scenes against the unchanged scene's reference, at the default level.
    changes = [("light", 1.02), ("light", 1.05), ("move", 0.5), ("move", 1.0), ("move", 2.0), ("albedo", 0.05)]
    changed = []
    for name in SCENES:
        reference = runner.render(name, None, POWER_SIZE, POWER_REFERENCE_SPP, 100000 + POWER_REFERENCE_SPP)
        for change in changes:
            for seed in range(1, POWER_SEEDS + 1):
                test = runner.render(name, change, POWER_SIZE, POWER_TEST_SPP, 500 + seed)
                changed.append((f"{name}-{change[0]}{change[1]:g}-s{seed}", test, reference, (name, change)))
    power = defaultdict(lambda: [0, 0])
    results = runner.compare_all([(label, test, reference) for label, test, reference, _ in changed], 1e-3)
    for label, _, _, key in changed:
        power[key][0] += results[label][0] == 2
        power[key][1] += 1

    print(f"False alarms of same-scene pairs (Clopper-Pearson 95% intervals); {time.time() - started:.0f} s in all, "
          f"{runner.render_seconds:.0f} s of it rendering")
    print(f"| pairs | n | at 0.05 | 95% interval | at 1e-3 | 95% interval |")
    print(f"|---|---|---|---|---|---|")
    groups = []
    for (group, level) in alarms:
        if group not in groups:
            groups.append(group)
    for group in groups:
        cells = []
        for level in LEVELS:
            k, n = alarms[(group, level)]
            lo, hi = clopper_pearson(k, n)
            cells.append(f"{k}/{n} = {k / n:.3f} | {lo:.4f}-{hi:.4f}")
        print(f"| {group} | {alarms[(group, LEVELS[0])][1]} | " + " | ".join(cells) + " |")
    for (level, rule), count in sorted(rules_seen.items()):
        print(f"  at {level:g}: {rule}: {count}")
    print(f"\nPower at the default 1e-3: {POWER_SIZE}x{POWER_SIZE}, {POWER_TEST_SPP} spp against {POWER_REFERENCE_SPP} spp, "
          f"{POWER_SEEDS} seeds each (failures / renders)")
    print("| change | " + " | ".join(SCENES) + " |")
    print("|---|" + "---|" * len(SCENES))
    for change in changes:
        label = {"light": f"light x{change[1]:g}", "move": f"object moved {change[1]:g} px",
                 "albedo": f"albedo -{change[1]:g}"}[change[0]]
        print(f"| {label} | " + " | ".join(f"{power[(n, change)][0]}/{power[(n, change)][1]}" for n in SCENES) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
