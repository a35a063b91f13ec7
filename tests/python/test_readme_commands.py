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


# --- Every other README command (command line and Python), as typed -------------------------

# Commands that run for minutes or hours (a dataset build, a training, the fuzzers): checked
# with --help only, which proves the command exists and parses; everything else runs in full.
LONG = ("./sinc data build", "./sinc train", "./sinc eval", "build/sinc-train-prior", "scripts/fuzz.sh",
        "scripts/train-parallel.sh")


def _readme_block(heading: str, lang: str) -> str:
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    section = text[text.index(heading):]
    return re.search(rf"```{lang}\n(.*?)```", section, re.S).group(1)


def _scratch(tmp_path):
    """A folder that looks like the clone (its top-level entries linked) where outputs land."""
    for name in os.listdir(ROOT):
        if not name.startswith("."):
            os.symlink(os.path.join(ROOT, name), tmp_path / name)
    return tmp_path


def _env():
    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


def test_readme_command_line_works_as_typed(tmp_path):
    cwd = _scratch(tmp_path)
    lines = [ln.split("  #")[0].strip() for ln in _readme_block("### Command line", "sh").replace("\\\n", " ").splitlines()]
    commands = [ln for ln in lines if ln]
    assert len(commands) >= 8, commands
    ran = 0
    for line in commands:
        argv = shlex.split(line)
        long = next((p for p in LONG if line.startswith(p)), None)
        if long:
            argv = shlex.split(long) + ["--help"]
        r = subprocess.run(argv, cwd=cwd, env=_env(), capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, f"{line}\n{r.stdout[-1500:]}{r.stderr[-1500:]}"
        assert "usage" in (r.stdout + r.stderr).lower() if long else True, line
        for flag in ("--out", "--bvh", "--png"):
            if flag in argv and not long:
                out = argv[argv.index(flag) + 1]
                if "--samples" in argv and int(argv[argv.index("--samples") + 1]) > 1:
                    out = out.replace(".", "_1.", 1)
                assert (cwd / out).stat().st_size > 0, f"{line}: {out} missing"
        ran += not long
    assert ran >= 5


def test_readme_python_works_as_typed(tmp_path):
    """Each statement of the README's Python block in order; the ones whose comment names
    SincWarning / SincError must warn / raise exactly that."""
    cwd = _scratch(tmp_path)
    script = r'''
import ast, sys, warnings
source = open(sys.argv[1]).read()
lines = source.splitlines()
scope = {}
for node in ast.parse(source).body:
    code = "\n".join(lines[node.lineno - 1:node.end_lineno])
    comment = lines[node.end_lineno - 1]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            exec(compile(ast.Module([node], []), "README", "exec"), scope)
            raised = None
        except Exception as exc:  # noqa: BLE001 - reported below
            raised = exc
    sinc = scope.get("sinc")
    if "SincError" in comment:
        assert isinstance(raised, sinc.SincError), (code, raised)
        continue
    assert raised is None, (code, repr(raised))
    if "SincWarning" in comment:
        assert any(issubclass(w.category, sinc.SincWarning) for w in caught), code
print("ok", len(ast.parse(source).body))
'''
    (cwd / "block.py").write_text(_readme_block("### Python", "python"))
    (cwd / "run_block.py").write_text(script)
    env = dict(_env(), PYTHONPATH=os.path.join(ROOT, "python"))
    r = subprocess.run(["/usr/bin/python3", "run_block.py", "block.py"], cwd=cwd, env=env, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-3000:]
    assert r.stdout.startswith("ok"), r.stdout
    for name in ("walk_wave.bvh", "walk_wave.npz", "shot.png"):
        assert (cwd / name).stat().st_size > 0, name
