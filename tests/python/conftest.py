"""Shared by the Python suites: the repository, the built command line, and running it."""
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = os.environ.get("TILLSIM_CLI", str(ROOT / "build" / "bin" / "tillsim"))


def cli(*args, check=True, cwd=ROOT):
    """Runs the command line from the repository's root; its CompletedProcess."""
    p = subprocess.run([CLI, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"tillsim {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p

# Paths as the command line is given them: relative to the repository's root, for every test and
# for what a test module computes when it is imported.
os.chdir(ROOT)
