"""Packaging metadata: the 4.2+ extension manifest, the 3.x bl_info, pyproject's entry point."""
import ast
import os
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_blender_manifest_has_the_schema_1_0_0_fields():
    with open(os.path.join(ROOT, "blender_manifest.toml"), "rb") as f:
        m = tomllib.load(f)
    assert m["schema_version"] == "1.0.0"
    for key in ("id", "version", "name", "tagline", "maintainer", "type", "license", "blender_version_min"):
        assert key in m, key
    assert m["type"] == "add-on" and m["id"] == "sinc_blender"
    assert len(m["tagline"]) <= 64 and not m["tagline"].endswith((".", "!", "?"))
    assert tuple(int(x) for x in m["blender_version_min"].split(".")) >= (4, 2, 0)
    assert all(lic.startswith("SPDX:") for lic in m["license"])


def test_bl_info_targets_blender_3():
    tree = ast.parse(open(os.path.join(ROOT, "addon", "__init__.py")).read())
    info = next(ast.literal_eval(node.value) for node in tree.body
                if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "bl_info")
    assert info["blender"] >= (3, 0, 0) and info["blender"] < (4, 2, 0)
    assert info["category"] and info["location"].startswith("View3D")


def test_the_sinc_package_never_imports_bpy():
    for name in os.listdir(os.path.join(ROOT, "python", "sinc")):
        if name.endswith(".py"):
            text = open(os.path.join(ROOT, "python", "sinc", name)).read()
            assert "import bpy" not in text, name


def test_pyproject_declares_the_console_script():
    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as f:
        p = tomllib.load(f)
    assert p["project"]["scripts"]["sinc"] == "sinc.cli:main"
    assert p["project"]["name"] == "sinc"


def test_type_stub_lists_exactly_the_compiled_names():
    import sinc._native as native
    tree = ast.parse(open(os.path.join(ROOT, "python", "sinc", "_native.pyi")).read())
    stub = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    stub |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    compiled = {k for k in dir(native) if not k.startswith("_")}
    assert stub == compiled
