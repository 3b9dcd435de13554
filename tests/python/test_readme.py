"""The README's Python example runs exactly as printed."""
import os
import re
import subprocess
import sys

from helpers import SOURCE_DIR


def readme_example():
    text = (SOURCE_DIR / "README.md").read_text()
    section = text.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 1, "the README's Python section should hold one ```python block"
    return blocks[0]


def test_readme_example_runs(tmp_path):
    code = readme_example()
    assert len(code.strip().splitlines()) == 5
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=dict(os.environ),
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert re.fullmatch(r"<tetmesh\.Mesh: 1000 points, \d+ tets, \d+ faces, 0 edges> True\n",
                        run.stdout), run.stdout
    assert (tmp_path / "random.1.node").is_file() and (tmp_path / "random.1.ele").is_file()
