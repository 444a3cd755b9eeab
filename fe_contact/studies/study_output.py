"""What the study scripts share: running fe_contact on a specification, and their Markdown table
on stdout and, with --out, in a file."""
import subprocess


def run_fe_contact(fe_contact, spec, table, n_procs=1):
    """`fe_contact run SPEC -o TABLE` on n_procs MPI ranks (radii over ranks)."""
    cmd = [fe_contact, "run", spec, "-o", table, "--quiet"]
    if n_procs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(n_procs)] + cmd
    subprocess.run(cmd, check=True)


def emit(lines, out=None):
    text = "\n".join(lines)
    print(text)
    if out:
        with open(out, "w") as f:
            f.write(text + "\n")
