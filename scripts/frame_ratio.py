#!/usr/bin/env python3
"""Times the viewer's frame for several builds, alternated, against the first (not in CI).

Each round runs every command in turn as
`xvfb-run -a ... COMMAND view --size SIZE --frames 6 --animate orbit`, reads the viewer's
median frame time (the five frames after the first; the camera turns, so the G-buffer, the
cut and the receiver pass run every frame) and prints it with its ratio to the first
command's in the same round. Rounds alternate the builds so that a slow spell of a shared
machine falls on all of them; at the end, per command, the ratios' range and median and the
ratio of the mean frames.

    python3 scripts/frame_ratio.py --rounds 8 --size 64x48 \\
        "/tmp/day/target/release/sgltc" "target/release/sgltc --cull 2e-4"

A command is a binary and the flags it is run with, quoted as one argument. Needs Xvfb
(`bash scripts/setup.sh test`). Time only on an otherwise idle machine.
"""

import argparse
import os
import re
import shlex
import statistics
import subprocess
import sys

MEDIAN = re.compile(r"median frame time over \d+ frame\(s\): ([0-9.]+) ms wall")


def frame_ms(command: str, size: str) -> float:
    binary, *flags = shlex.split(command)
    argv = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", binary, "view"]
    argv += ["--size", size, "--frames", "6", "--animate", "orbit", *flags]
    env = dict(os.environ)
    env.setdefault("XDG_RUNTIME_DIR", "/tmp/sgltc-xdg")
    os.makedirs(env["XDG_RUNTIME_DIR"], exist_ok=True)
    run = subprocess.run(argv, capture_output=True, text=True, env=env)
    found = MEDIAN.search(run.stdout + run.stderr)
    if run.returncode != 0 or not found:
        sys.exit(f"frame_ratio: `{command}` gave no median frame (exit {run.returncode}):\n{run.stderr[-2000:]}")
    return float(found.group(1))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--size", default="64x48")
    parser.add_argument("commands", nargs="+", help="the baseline first, then the builds to compare with it")
    args = parser.parse_args()
    if len(args.commands) < 2:
        parser.error("give a baseline and at least one command to compare with it")
    frames = {c: [] for c in args.commands}
    base = args.commands[0]
    for r in range(1, args.rounds + 1):
        cells = []
        for c in args.commands:
            ms = frame_ms(c, args.size)
            frames[c].append(ms)
            cells.append(f"{ms:.0f} ms" if c == base else f"{ms:.0f} ms ({ms / frames[base][-1]:.2f}x)")
        print(f"round {r}: " + " | ".join(cells), flush=True)
    print(f"baseline `{base}`: {min(frames[base]):.0f}-{max(frames[base]):.0f} ms")
    for c in args.commands[1:]:
        ratios = [a / b for a, b in zip(frames[c], frames[base])]
        print(
            f"`{c}`: {min(frames[c]):.0f}-{max(frames[c]):.0f} ms; x the baseline per round "
            f"{', '.join(f'{x:.2f}' for x in ratios)}; median {statistics.median(ratios):.2f}x, "
            f"by the means {statistics.mean(frames[c]) / statistics.mean(frames[base]):.2f}x"
        )


if __name__ == "__main__":
    main()
