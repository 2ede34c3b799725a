#!/usr/bin/env python3
"""Writes tests/cases/ptx_path_known.txt: the cases the PTX path (VKSIM_EXECUTOR=ptx) cannot run
yet, each with the reason, by running every family on vksim's PTX path without the list.

    python3 tests/cases/gen/gen_ptx_path_known.py BUILD_DIR

A case whose pipeline the ICD refuses is "refused: <the translator's or executor's message>";
one that runs but fails its expectations is "differs: <the first failure line>". The suite
(cases.<family>.ptx) checks that every refused case still fails to build, so the list cannot go
stale silently. Standard library only.
"""
import collections
import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main() -> int:
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build").resolve()
    runner = build / "tests/cases/vksim_case_runner"
    env = dict(os.environ, VK_DRIVER_FILES=str(build / "vksim_icd.json"), VKSIM_WARP_SIZE="32",
               VKSIM_EXECUTOR="ptx")
    env.pop("VKSIM_CASES_PTX_KNOWN", None)
    families = sorted(p.name for p in ROOT.iterdir() if p.is_dir() and any(p.glob("*.case")))
    known: dict[str, str] = {}
    counts = collections.Counter()
    for family in families:
        # One stream, so vksim's messages (stderr) stay next to the test they belong to.
        run = subprocess.run([str(runner), f"--gtest_filter={family}.*"], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, timeout=1800)
        current = None
        reason = None
        failure = None
        for line in run.stdout.splitlines():
            started = re.match(r"\[ RUN      \] (\S+)", line)
            if started:
                current = started.group(1).split("/")[0]
                reason = failure = None
                continue
            refused = re.search(r"on the PTX path: (.*)$", line)
            if refused and current:
                reason = refused.group(1)
                continue
            if current and failure is None and ("Failure" in line or "lost" in line):
                failure = line.strip()
            ended = re.match(r"\[  FAILED  \] (\S+) \(\d+ ms\)", line)  # not the summary's list
            if ended and ended.group(1).split("/")[0] == current and current not in known:
                if reason:
                    known[current] = "refused: " + re.sub(r"%\d+", "%N", reason)
                else:
                    known[current] = "differs: " + (failure or "its expectations fail")
                counts[known[current].split(":")[0]] += 1
    out = ROOT / "ptx_path_known.txt"
    lines = ["# Cases the PTX path (VKSIM_EXECUTOR=ptx) cannot run yet, with the reason.",
             "# Made by tests/cases/gen/gen_ptx_path_known.py; read by the cases.<family>.ptx tests.",
             "# refused: pipeline creation must fail (the suite checks it); differs: skipped."]
    lines += [f"{name} {why}" for name, why in sorted(known.items())]
    out.write_text("\n".join(lines) + "\n")
    print(f"{len(known)} cases listed ({dict(counts)}) in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
