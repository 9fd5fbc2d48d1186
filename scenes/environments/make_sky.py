#!/usr/bin/env python3
"""Writes sky.exr beside this script: a 256 x 128 equirectangular sky with a sun.

The mapping is Versor's (renderer/lights/environment_map.h): row 0 looks straight up, the
image centre looks down -z, u = 0.75 is +x. Above the horizon the radiance blends from a deep
blue zenith to a pale horizon (exponent on the elevation); below it a flat grey ground. The sun
is a disk of 2.5 degrees radius (about 3.5 pixels across, so importance sampling finds it),
40 degrees above the horizon towards (+x, -z): behind and to the right of a camera on +z
looking at the origin it lights the front, with shadows falling left and towards the camera.
Each pixel averages 8 x 8 sub-samples so the disk's edge is antialiased. The pixels go out as
a PFM (float, exact), which oiiotool turns into a half-float, zip-compressed EXR.
Standard library and oiiotool only; the pixels are deterministic (OIIO stamps a DateTime).

    python3 scenes/environments/make_sky.py
"""
import math
import pathlib
import struct
import subprocess
import tempfile

WIDTH, HEIGHT = 256, 128
ZENITH = (0.10, 0.25, 0.75)
HORIZON = (0.75, 0.85, 1.00)
GROUND = (0.45, 0.43, 0.40)  # about the sunlit ground disk of obj-under-sky.json, so its rim blends in
SUN_RADIANCE = (900.0, 820.0, 700.0)  # about 5 W/m^2 of irradiance, against about 2 from the sky
SUN_RADIUS = math.radians(2.5)
SUN_ELEVATION, SUN_AZIMUTH = math.radians(40), math.radians(50)  # azimuth from -z towards +x
SUB = 8


def direction(u, v):
    phi, theta = (u - 0.5) * 2 * math.pi, v * math.pi
    return (math.sin(theta) * math.sin(phi), math.cos(theta), -math.sin(theta) * math.cos(phi))


SUN = (math.cos(SUN_ELEVATION) * math.sin(SUN_AZIMUTH), math.sin(SUN_ELEVATION),
       -math.cos(SUN_ELEVATION) * math.cos(SUN_AZIMUTH))


def radiance(d):
    if sum(a * b for a, b in zip(d, SUN)) > math.cos(SUN_RADIUS):
        return SUN_RADIANCE
    if d[1] < 0:
        return GROUND
    w = (1 - d[1]) ** 4  # 1 at the horizon, 0 at the zenith
    return tuple(z + (h - z) * w for z, h in zip(ZENITH, HORIZON))


def pixel(x, y):
    total = [0.0, 0.0, 0.0]
    for sy in range(SUB):
        for sx in range(SUB):
            r = radiance(direction((x + (sx + 0.5) / SUB) / WIDTH, (y + (sy + 0.5) / SUB) / HEIGHT))
            total = [t + c for t, c in zip(total, r)]
    return [t / SUB**2 for t in total]


def main():
    rows = [[pixel(x, y) for x in range(WIDTH)] for y in range(HEIGHT)]
    out = pathlib.Path(__file__).with_name("sky.exr")
    with tempfile.TemporaryDirectory() as tmp:
        pfm = pathlib.Path(tmp) / "sky.pfm"
        with open(pfm, "wb") as f:
            f.write(f"PF\n{WIDTH} {HEIGHT}\n-1.0\n".encode())  # -1: little-endian
            for row in reversed(rows):  # PFM stores the bottom row first
                f.write(struct.pack(f"<{3 * WIDTH}f", *(c for p in row for c in p)))
        subprocess.run(["oiiotool", str(pfm), "-d", "half", "--compression", "zip",
                        "--nosoftwareattrib", "-o", str(out)], check=True)


if __name__ == "__main__":
    main()
