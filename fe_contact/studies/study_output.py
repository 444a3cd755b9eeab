"""What the study scripts share: running fe_contact on a specification, the arguments and the
second run of the studies that compare a table with fe_contact on its changed spec, and their
Markdown table on stdout and, with --out, in a file."""
import argparse
import os
import subprocess

import yaml


def run_fe_contact(fe_contact, spec, table, n_procs=1):
    """`fe_contact run SPEC -o TABLE` on n_procs MPI ranks (radii over ranks)."""
    cmd = [fe_contact, "run", spec, "-o", table, "--quiet"]
    if n_procs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(n_procs)] + cmd
    subprocess.run(cmd, check=True)


def table_comparison_args(keep_option, keep_help):
    """FE_CONTACT TABLE SPEC [--np N] [--out FILE] [--KEEP FILE]: a study of TABLE against
    fe_contact on its SPEC, changed (returns the parsed arguments; the kept table is a.keep)."""
    ap = argparse.ArgumentParser()
    ap.add_argument("fe_contact")
    ap.add_argument("table")
    ap.add_argument("spec")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--out")
    ap.add_argument("--" + keep_option, dest="keep", metavar="FILE", help=keep_help + " (and reuse it if it exists)")
    return ap.parse_args()


def second_table(a, spec, tmp, name):
    """The table of `spec` (a dict, its 'output' dropped): a.keep if that exists (an earlier
    run's), else fe_contact run into a.keep or tmp/NAME.h5."""
    out = a.keep or os.path.join(tmp, name + ".h5")
    if not (a.keep and os.path.exists(a.keep)):
        spec = dict(spec)
        spec.pop("output", None)
        path = os.path.join(tmp, name + ".yaml")
        with open(path, "w") as f:
            yaml.safe_dump(spec, f)
        run_fe_contact(a.fe_contact, path, out, a.np)
    return out


def emit(lines, out=None):
    text = "\n".join(lines)
    print(text)
    if out:
        with open(out, "w") as f:
            f.write(text + "\n")
