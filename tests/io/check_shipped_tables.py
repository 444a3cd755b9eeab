#!/usr/bin/env python3
"""The shipped tables and packings are citable: made from a clean commit of this repository,
from the specification beside them, with the unit string the format defines, and a packing
names the table bytes it was made with.

  check_shipped_tables.py REPO_DIR

For every contact table in REPO_DIR/tables (format madem-contact-table):
  - git_commit is a full commit id, not "-dirty" or "unknown", and (in a clone with history)
    a commit of this repository;
  - unit_system is the writer's ("nm, ns, fg; ..."; tables/FORMAT.md, units.hpp);
  - the specification tables/<name>.yaml exists and every key and value in it appears in the
    resolved input_config stored in the table (a table is stale when its spec changed);
  - FE tables: every pair's mesh_info names the BLAS library and the large-strain caveat;
  - a table whose spec asks for error_bars / node_check is format 1.1 and every pair carries the
    mesh error estimates / the node check of every radius interval (verdicts are listed, not judged).
For every packing in REPO_DIR/tables: its table_sha256 is the SHA-256 of the table it names.
Exit 1 with every problem listed.
"""
import os
import sys

import h5py
import yaml

from shipped_provenance import commit_problem, history, sha256

UNIT_SYSTEM = "nm, ns, fg; force nN, energy aJ, stress GPa, surface energy J m-2"


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def contained(spec, stored, where, problems):
    """Every key/value of `spec` is in `stored` (recursively; lists element by element)."""
    if isinstance(spec, dict):
        if not isinstance(stored, dict):
            problems.append(f"{where}: the table stores {stored!r}, the spec a section")
            return
        for k, v in spec.items():
            if k not in stored:
                problems.append(f"{where}.{k}: in the spec, not in the table's input_config")
            else:
                contained(v, stored[k], f"{where}.{k}", problems)
    elif isinstance(spec, list):
        if not isinstance(stored, list) or len(stored) != len(spec):
            problems.append(f"{where}: the spec's list differs from the table's")
            return
        for i, (a, b) in enumerate(zip(spec, stored)):
            contained(a, b, f"{where}[{i}]", problems)
    else:
        same = spec == stored or (isinstance(spec, (int, float)) and isinstance(stored, (int, float))
                                  and float(spec) == float(stored))
        if not same:
            problems.append(f"{where}: spec {spec!r}, table {stored!r}")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    repo = sys.argv[1]
    tables = os.path.join(repo, "tables")
    shallow = history(repo)
    problems = []
    n_tables = n_packings = 0
    for name in sorted(os.listdir(tables)):
        if not name.endswith(".h5"):
            continue
        path = os.path.join(tables, name)
        with h5py.File(path, "r") as h:
            fmt = text(h.attrs.get("format", ""))
            commit = text(h.attrs.get("git_commit", ""))
            if why := commit_problem(repo, commit, shallow):
                problems.append(f"{name}: git_commit {why}")
            if fmt == "madem-packing":
                n_packings += 1
                table_file = text(h.attrs.get("table_file", ""))
                want = text(h.attrs.get("table_sha256", ""))
                tpath = os.path.join(repo, table_file)
                if not os.path.isfile(tpath):
                    problems.append(f"{name}: names table {table_file}, which is not there")
                else:
                    got = sha256(tpath)
                    if got != want:
                        problems.append(f"{name}: made with {table_file} sha256 {want[:12]}…, the file is now "
                                        f"{got[:12]}… (re-prepare the packing)")
                continue
            if fmt != "madem-contact-table":
                problems.append(f"{name}: unknown format '{fmt}'")
                continue
            n_tables += 1
            unit = text(h.attrs.get("unit_system", ""))
            if unit != UNIT_SYSTEM:
                problems.append(f"{name}: unit_system '{unit}', the format's is '{UNIT_SYSTEM}'")
            spec_path = os.path.join(tables, name[:-3] + ".yaml")
            spec = yaml.safe_load(open(spec_path)) if os.path.isfile(spec_path) else None
            if not os.path.isfile(spec_path):
                problems.append(f"{name}: no specification {os.path.basename(spec_path)} beside it")
            else:
                stored = yaml.safe_load(text(h.attrs.get("input_config", "")))
                before = len(problems)
                contained(spec, stored, name[:-3] + ".yaml", problems)
                if len(problems) > before:
                    problems.insert(before, f"{name}: stale against its specification:")
            if text(h.attrs.get("source", "")) == "fe":
                for pname, g in h["pairs"].items():
                    mi = text(g.attrs.get("mesh_info", ""))
                    for needle in ("(BLAS ", "large strain"):
                        if needle not in mi:
                            problems.append(f"{name}: pair {pname}: mesh_info does not name '{needle.strip('( ')}'")
            asks = spec or {}
            if asks.get("error_bars") is not None or asks.get("node_check") is not None:
                if text(h.attrs.get("format_version", "")) != "1.1":
                    problems.append(f"{name}: its spec asks for error estimates, format_version is "
                                    f"{text(h.attrs.get('format_version', ''))}, not 1.1")
            for pname, g in h["pairs"].items():
                n = len(g["radius"])
                if asks.get("error_bars") is not None:
                    if "mesh_error_force_relative" not in g or len(g["mesh_error_force_relative"]) != n:
                        problems.append(f"{name}: pair {pname}: no mesh error estimate for every radius")
                    elif any(f"radius_{k:03d}/{b}/force_error" not in g for k in range(n) for b in ("loading", "retraction")):
                        problems.append(f"{name}: pair {pname}: per-sample force_error missing")
                if asks.get("node_check") is not None:
                    nc = g.get("node_check")
                    if nc is None or len(nc["passed"]) != n - 1:
                        problems.append(f"{name}: pair {pname}: no node check of every radius interval")
                    else:
                        bad = [f"{nc['radius_low'][i]:.4g}-{nc['radius_high'][i]:.4g} nm" for i in range(n - 1)
                               if nc["passed"][i] != 1.0]
                        print(f"{name}: pair {pname}: {n} radii, node check {n - 1 - len(bad)} of {n - 1} intervals pass"
                              + (f" (not: {', '.join(bad)})" if bad else ""))
    for p in problems:
        print("FAIL: " + p)
    print(f"{n_tables} tables, {n_packings} packings checked")
    if problems:
        sys.exit(1)
    print("shipped tables are clean, current and correctly labelled")


if __name__ == "__main__":
    main()
