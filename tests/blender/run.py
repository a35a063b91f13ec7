"""Runs pytest inside Blender:

    blender -b --factory-startup --python-exit-code 1 --python tests/blender/run.py -- [pytest args]

Arguments up to "--" belong to Blender; the rest go to pytest (default: this folder). The
add-on is made importable as `sinc_blender` (a link in a temporary user-scripts folder when
the environment has not installed it) and the exit status is pytest's.
"""
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def _expose_addon() -> None:
    import addon_utils
    if any(m.__name__ == "sinc_blender" for m in addon_utils.modules()):
        return
    scripts = tempfile.mkdtemp(prefix="sinc-blender-tests-")
    os.makedirs(os.path.join(scripts, "addons"))
    os.symlink(os.path.join(ROOT, "addon"), os.path.join(scripts, "addons", "sinc_blender"))
    addon_utils.paths = (lambda original: (lambda: original() + [os.path.join(scripts, "addons")]))(addon_utils.paths)
    sys.path.insert(0, os.path.join(scripts, "addons"))


def main() -> int:
    import glob
    # The in-tree package when it has been built (python/sinc/_native*.so); else whatever
    # `sinc` the environment provides (PYTHONPATH, pip install). SINC_TEST_INSTALLED=1 forces the latter.
    python_dir = os.path.join(ROOT, "python")
    built = glob.glob(os.path.join(python_dir, "sinc", "_native*.so"))
    if built and os.environ.get("SINC_TEST_INSTALLED") != "1" and python_dir not in sys.path:
        sys.path.insert(0, python_dir)
    _expose_addon()
    import pytest
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if not any(os.path.exists(a.split("::")[0]) for a in args if not a.startswith("-")):
        args = args + [HERE]  # no test path given (e.g. only "-k name"): this folder
    return pytest.main(["-p", "no:cacheprovider", "--rootdir", HERE] + args)


sys.exit(main())
