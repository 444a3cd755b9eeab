"""What the shipped-data checks (check_shipped_tables.py, check_shipped_results.py) share: the
clone's history state, whether a recorded commit is a clean commit of this repository, and the
SHA-256 of a file."""
import hashlib
import re
import subprocess


def history(repo):
    """'false' in a clone with full history, 'true' in a shallow one, '' outside git."""
    return subprocess.run(["git", "-C", repo, "rev-parse", "--is-shallow-repository"], capture_output=True,
                          text=True).stdout.strip()


def commit_problem(repo, commit, shallow):
    """Why `commit` (as recorded by a program) is not a clean commit of this repository, or None.
    Whether it is in the repository is checked only where the history is all there."""
    if not re.fullmatch(r"[0-9a-f]{40}", commit):
        return f"'{commit}' is not a clean commit (made from an uncommitted tree?)"
    if shallow == "false" and subprocess.run(["git", "-C", repo, "cat-file", "-e", commit + "^{commit}"],
                                             capture_output=True).returncode != 0:
        return f"{commit} is not a commit of this repository"
    return None


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()
