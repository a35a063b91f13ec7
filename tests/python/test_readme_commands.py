"""The README's headless batch command, run exactly as a user types it after `make demo`: from the
repository root, without PYTHONPATH (issue "Blender where users are", part 1)."""
import os
import re
import shlex
import shutil
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _readme_batch_command() -> list[str]:
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    section = text[text.index("### Headless batch"):]
    block = re.search(r"```sh\n(.*?)```", section, re.S).group(1)
    return shlex.split(block.replace("\\\n", " "))


def test_readme_batch_command_works_as_typed(tmp_path):
    blender = shutil.which("blender")
    if blender is None:
        pytest.fail("blender is not installed (scripts/install-deps.sh installs it)")
    argv = _readme_batch_command()
    assert argv[:4] == ["blender", "-b", "--python", "addon/batch.py"], argv
    # Outputs go to a scratch folder; the command is otherwise the README's, word for word.
    outputs = {"--out", "--npz", "--bvh", "--render"}
    argv = [str(tmp_path / os.path.basename(a)) if i and argv[i - 1] in outputs else a for i, a in enumerate(argv)]
    argv[3] = os.path.join(ROOT, argv[3])
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    r = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "sinc batch: error" not in r.stdout + r.stderr, r.stderr[-2000:]
    for name in ("out.blend", "out_1.npz", "out_3.bvh", "preview.png"):
        assert (tmp_path / name).stat().st_size > 0, name
