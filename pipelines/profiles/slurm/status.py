#!/usr/bin/env python3
"""Snakemake cluster-status script for Slurm: prints running, success or failed for a job id.

Without it Snakemake learns of a job's end only from the job itself, so a job that Slurm ends
(time limit, out of memory, node failure, scancel) would be waited for for ever. Asks scontrol
(jobs the controller still holds), then sacct (accounting, where the site has it)."""
import subprocess
import sys

FAILED = {"BOOT_FAIL", "CANCELLED", "DEADLINE", "FAILED", "NODE_FAIL", "OUT_OF_MEMORY", "PREEMPTED",
          "REVOKED", "TIMEOUT"}


def state_of(job: str) -> str:
    try:
        out = subprocess.run(["scontrol", "-o", "show", "job", job], capture_output=True, text=True,
                             timeout=60).stdout
        for field in out.split():
            if field.startswith("JobState="):
                return field.split("=", 1)[1]
    except (OSError, subprocess.TimeoutExpired):
        pass
    try:
        out = subprocess.run(["sacct", "-X", "-n", "-P", "-o", "State", "-j", job], capture_output=True,
                             text=True, timeout=60).stdout.split()
        if out:
            return out[0].split()[0]
    except (OSError, subprocess.TimeoutExpired):
        pass
    return "UNKNOWN"


def main() -> None:
    state = state_of(sys.argv[1].split(";")[0])
    if state == "COMPLETED":
        print("success")
    elif state.rstrip("+") in FAILED:
        print("failed")
    else:  # PENDING, RUNNING, COMPLETING, SUSPENDED, … or not (yet) known
        print("running")


if __name__ == "__main__":
    main()
