#!/usr/bin/env python3
"""Whole-process timing of sasim against SUMO on the same scenarios, the two alternating.

Usage: whole_process.py ROUNDS NAME SASIM_CMD [SUMO_CMD]

Each command is one shell string, run ROUNDS times; when SUMO_CMD is given the two alternate
(sasim, SUMO, sasim, ...) so that a change in the machine's load hits both alike. Prints the
median wall and CPU (user + system) seconds of each, and the ratios SUMO / sasim. These
machines are shared and noisy: the ratios mean more than the times, and the CPU ratio more
than the wall ratio.
"""
import resource
import statistics
import subprocess
import sys
import time


def run(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    # SUMO warns on stderr for every teleport; shown only if the command fails.
    done = subprocess.run(cmd, shell=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {cmd}\n{done.stderr}")
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    rounds, name, sasim = int(sys.argv[1]), sys.argv[2], sys.argv[3]
    sumo = sys.argv[4] if len(sys.argv) == 5 else None
    times = {"sasim": [], "sumo": []}
    for _ in range(rounds):
        times["sasim"].append(run(sasim))
        if sumo:
            times["sumo"].append(run(sumo))

    def med(key, i):
        return statistics.median(t[i] for t in times[key])

    line = f"{name}: sasim {med('sasim', 0):.3f} s wall, {med('sasim', 1):.3f} s CPU"
    if sumo:
        line += f"; SUMO {med('sumo', 0):.3f} s wall, {med('sumo', 1):.3f} s CPU"
        line += f"; ratio SUMO/sasim {med('sumo', 0) / med('sasim', 0):.1f}x wall, {med('sumo', 1) / med('sasim', 1):.1f}x CPU"
    print(line + f" (medians of {rounds})", flush=True)


if __name__ == "__main__":
    main()
