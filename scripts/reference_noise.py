#!/usr/bin/env python3
"""How the Monte Carlo reference's noise falls with its samples per pixel.

Renders the `indirect` output of `sgltc render --mode reference` at each sample count of
`--spp`, with two seeds each, and prints one JSON line per count:

- `noise`: one seed's relative RMSE, estimated as the two seeds' relative RMSE (as `sgltc
  compare` computes it) over √2;
- `falls_by`: the previous count's noise over this one's, and `expected` the √ of the samples'
  ratio that an estimator of finite variance falls by (2 for 4× the samples);
- `peak`: the largest difference of the two seeds in one pixel and channel, over that pixel's
  value plus the image's mean (so that dark pixels do not count for more): a firefly keeps it
  high while the noise falls;
- `vs_last`: this count's two-seed mean against the last count's (relative RMSE). A seed is
  one stream of samples, so a smaller count's image holds the first samples of the last's: this
  is how far the running estimate is from where it ends, which falls steadily unless a rare
  large sample (a firefly) arrives late.

Without `--mis` the reference samples points on the reflectors alone, whose variance is
unbounded where a glossy receiver sees a glossy reflector at grazing distance; `--mis` adds a
sample of the receiver's BRDF (README, *The reference*). Standard library only.

    python3 scripts/reference_noise.py --size 40x30 --spp 256,1024,4096 -- --mis
    python3 scripts/reference_noise.py --scene every.json --size 40x30 --spp 256,1024,4096 \\
        -- --mis --visibility on

Arguments after `--` go to every `sgltc render`. It prints progress on stderr. With `--keep
DIR --reuse` it reads the images a run with `--keep DIR` left there instead of rendering.
"""

import argparse
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import time


def read_pfm(path):
    """A colour PFM as (width, height, flat list of floats)."""
    with open(path, "rb") as f:
        data = f.read()
    parts = []
    pos = 0
    while len(parts) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        parts.append(data[pos:end].decode("ascii"))
        pos = end
    pos += 1  # the single whitespace byte after the scale
    if parts[0] != "PF":
        sys.exit(f"reference_noise: {path} is not a colour PFM")
    w, h, scale = int(parts[1]), int(parts[2]), float(parts[3])
    fmt = "<" if scale < 0 else ">"
    count = w * h * 3
    values = struct.unpack(f"{fmt}{count}f", data[pos:pos + 4 * count])
    return w, h, values


def relative_rmse(a, b):
    """`sgltc compare`'s relative RMSE of a against b: RMSE over b's root mean square."""
    se = sum((x - y) ** 2 for x, y in zip(a, b))
    ss = sum(y * y for y in b)
    return math.sqrt(se / ss) if ss > 0 else math.inf


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scene", help="scene file (default: the embedded default scene)")
    p.add_argument("--size", default="40x30")
    p.add_argument("--spp", default="256,1024,4096", help="comma-separated sample counts, rising")
    p.add_argument("--seeds", default="1,2", help="two seeds")
    p.add_argument("--sgltc", default="sgltc", help="the sgltc binary")
    p.add_argument("--keep", help="folder to keep the PFMs in (default: a temporary one)")
    p.add_argument("--reuse", action="store_true", help="read the PFMs in --keep instead of rendering")
    args = p.parse_args(argv)
    try:
        counts = [int(s) for s in args.spp.split(",")]
        seeds = [int(s) for s in args.seeds.split(",")]
    except ValueError:
        sys.exit("reference_noise: --spp and --seeds take comma-separated integers")
    if len(seeds) != 2 or not counts or any(c <= 0 for c in counts) or counts != sorted(set(counts)):
        sys.exit("reference_noise: give two seeds and rising positive sample counts")
    if args.reuse and not args.keep:
        sys.exit("reference_noise: --reuse reads the images of --keep DIR")
    folder = args.keep or tempfile.mkdtemp(prefix="reference_noise_")
    os.makedirs(folder, exist_ok=True)
    images = {}
    for n in counts:
        for s in seeds:
            hdr = os.path.join(folder, f"ref_{n}_{s}.pfm")
            if args.reuse:
                if not os.path.exists(hdr):
                    sys.exit(f"reference_noise: --reuse: {hdr} is missing")
                images[(n, s)] = read_pfm(hdr)[2]
                continue
            cmd = [args.sgltc, "render", "--size", args.size, "--mode", "reference", "--spp", str(n),
                   "--seed", str(s), "--output", "indirect", "--hdr", hdr,
                   "--out", os.path.join(folder, f"ref_{n}_{s}.png")]
            if args.scene:
                cmd += ["--scene", args.scene]
            cmd += extra
            start = time.time()
            print(f"reference_noise: {n} spp, seed {s} ...", file=sys.stderr, flush=True)
            run = subprocess.run(cmd, capture_output=True, text=True)
            if run.returncode != 0:
                sys.exit(f"reference_noise: {' '.join(cmd)} failed:\n{run.stderr}")
            print(f"reference_noise: {n} spp, seed {s}: {time.time() - start:.0f} s", file=sys.stderr, flush=True)
            images[(n, s)] = read_pfm(hdr)[2]
    last = counts[-1]
    mean_of = {n: [(x + y) / 2 for x, y in zip(images[(n, seeds[0])], images[(n, seeds[1])])] for n in counts}
    previous = None
    for n in counts:
        a, b = images[(n, seeds[0])], images[(n, seeds[1])]
        noise = relative_rmse(a, b) / math.sqrt(2)
        mean_value = sum(mean_of[n]) / len(mean_of[n])
        peak = max(abs(x - y) / (m + mean_value) for x, y, m in zip(a, b, mean_of[n])) if mean_value > 0 else math.inf
        line = {"spp": n, "noise": round(noise, 5), "peak": round(peak, 3)}
        if previous is not None:
            line["falls_by"] = round(previous[1] / noise, 3) if noise > 0 else None
            line["expected"] = round(math.sqrt(n / previous[0]), 3)
        if n != last:
            line["vs_last"] = round(relative_rmse(mean_of[n], mean_of[last]), 5)
        print(json.dumps(line), flush=True)
        previous = (n, noise)


if __name__ == "__main__":
    main()
