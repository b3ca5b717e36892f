"""docs/python.md's worked example runs as written: its Python blocks in order, in a folder that
has the repository's scenarios (so that the picture it saves lands there)."""
import re

from conftest import ROOT


def test_the_worked_example_runs(tmp_path, monkeypatch, capsys):
    text = (ROOT / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 4
    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    monkeypatch.chdir(tmp_path)
    scope = {}
    for block in blocks:
        exec(compile(block, "docs/python.md", "exec"), scope)
    out = capsys.readouterr().out
    # What the example's comments say it prints.
    assert "semi_continuous 15493.05 s" in out
    assert "got the string '35'" in out
    assert (tmp_path / "field_efficiency.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(scope["rows"]) == 3 * 15  # 3 areas × L/W 1, 1.5, ..., 8
