#!/usr/bin/env python3
"""Shipped campaign results are current: every run of results/<campaign>/ was made by a clean
commit of madem-dem on the table bytes shipped in tables/ today.

  check_shipped_results.py REPO_DIR

For every shipped campaign (its report.md tracked by git; every campaign outside a git clone),
every results/<campaign>/indents/<run>/summary.txt (and <run>/location_NN/summary.txt):
  - its header names madem-dem's git commit as a full id, not "-dirty" or "unknown", and (in a
    clone with history) a commit of this repository;
  - it names a table file whose name is one of tables/*.h5 and whose recorded SHA-256 is that
    file's SHA-256 now (a regenerated table makes the campaign stale: rerun it);
  - the campaign's report.md exists.
Exit 1 with every problem listed. (The packings are not kept in git: their bytes are not checked.)
"""
import glob
import itertools
import os
import re
import subprocess
import sys

from shipped_provenance import commit_problem, history, sha256

HEADER_COMMIT = re.compile(r"^# madem-dem \S+ \(git ([^)]*)\)")
HEADER_TABLE = re.compile(r"^# table (\S+) sha256 ([0-9a-f]{64})$")


def first_match(regex, lines):
    return next(filter(None, map(regex.match, lines)), None)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    repo = sys.argv[1]
    shallow = history(repo)
    tables = {os.path.basename(path): sha256(path) for path in glob.glob(os.path.join(repo, "tables", "*.h5"))}
    problems, n_runs, n_campaigns, stale = [], 0, 0, {}
    for campaign in sorted(glob.glob(os.path.join(repo, "results", "*", ""))):
        name = os.path.basename(os.path.dirname(campaign))
        summaries = sorted(glob.glob(os.path.join(campaign, "indents", "*", "summary.txt")) +
                           glob.glob(os.path.join(campaign, "indents", "*", "location_*", "summary.txt")))
        if not summaries:
            continue
        if shallow in ("true", "false") and not subprocess.run(
                ["git", "-C", repo, "ls-files", "--error-unmatch", os.path.join("results", name, "report.md")],
                capture_output=True).returncode == 0:
            continue  # a campaign run here but not shipped (results/smoke of a user's run): not ours to judge
        n_campaigns += 1
        if not os.path.isfile(os.path.join(campaign, "report.md")):
            problems.append(f"results/{name}: no report.md")
        commits = set()
        for s in summaries:
            run = os.path.relpath(s, repo)
            with open(s, encoding="utf-8") as f:
                head = [line.rstrip("\n") for line in itertools.islice(f, 4)]
            n_runs += 1
            m = first_match(HEADER_COMMIT, head)
            if not m:
                problems.append(f"{run}: no madem-dem provenance line")
            else:
                commits.add(m.group(1))
            t = first_match(HEADER_TABLE, head)
            if not t:
                problems.append(f"{run}: no table provenance line")
                continue
            table = os.path.basename(t.group(1))
            if table not in tables:
                problems.append(f"{run}: made with table {table}, which tables/ does not ship")
            elif tables[table] != t.group(2):
                stale.setdefault((name, table), []).append(run)
        for c in sorted(commits):
            if why := commit_problem(repo, c, shallow):
                problems.append(f"results/{name}: madem-dem commit {why}")
    for (name, table), runs in sorted(stale.items()):
        problems.append(f"results/{name}: {len(runs)} run(s) made with an older tables/{table} "
                        f"(e.g. {runs[0]}): rerun the campaign")
    if problems:
        print("\n".join(problems))
        print(f"FAIL: {len(problems)} problem(s) in {n_runs} runs of {n_campaigns} campaign(s)")
        sys.exit(1)
    print(f"shipped results are current: {n_runs} runs of {n_campaigns} campaign(s), clean commits, "
          f"the shipped table bytes")


if __name__ == "__main__":
    main()
