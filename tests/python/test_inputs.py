"""Input files from Python are opened by the command line's rule (regular files only, never
blocking)."""
import os
import subprocess
import sys

import tillsim


def test_a_fifo_as_the_scenario_is_an_input_error_at_once(tmp_path):
    # It blocked for ever, waiting for a writer: a child process under a timeout, so that a return
    # of that bug fails here instead of hanging the suite.
    fifo = tmp_path / "s.yaml"
    os.mkfifo(fifo)
    code = ("import sys, tillsim\n"
            "try:\n    tillsim.load_scenario(sys.argv[1])\n"
            "except tillsim.InputError as e:\n    print(e)\n")
    p = subprocess.run([sys.executable, "-c", code, str(fifo)], capture_output=True, text=True, timeout=60)
    assert p.stdout.strip() == f"{fifo}: cannot open: is a FIFO (named pipe), not a regular file", p.stderr
