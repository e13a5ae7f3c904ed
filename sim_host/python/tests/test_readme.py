"""The Python example of README.md runs as written (in a scratch directory
that sees the repository's sim_host/)."""
import os
import re
import subprocess
import sys

from conftest import ROOT


def test_readme_example(tmp_path):
    text = open(os.path.join(ROOT, "README.md")).read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1, "README.md should hold one Python example"
    os.symlink(os.path.join(ROOT, "sim_host"), tmp_path / "sim_host")
    (tmp_path / "example.py").write_text(blocks[0])
    p = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True,
                       env=dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=os.path.join(ROOT, "sim_host", "python")))
    assert p.returncode == 0, p.stderr
    assert re.match(r"1827 predictions; averaged vs full: \d\.\d\de-\d\d rad", p.stdout), p.stdout
    assert (tmp_path / "track.png").stat().st_size > 1000 and (tmp_path / "error.png").stat().st_size > 1000
