"""Shared fixtures of the in-Blender tests: each test starts from the factory scene with the
add-on enabled."""
import glob
import os

import pytest

bpy = pytest.importorskip("bpy")

ADDON = "sinc_blender"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def data_cache() -> str:
    return os.environ.get("SINC_DATA_CACHE") or os.path.join(ROOT, "build", "data-cache")


@pytest.fixture
def bandai_bvh():
    """Real mocap: a Bandai-Namco walk take (skips when the archives are not unpacked)."""
    files = sorted(glob.glob(os.path.join(data_cache(), "bandai-namco-2", "*", "data", "*_walk_normal_00*.bvh")))
    if not files:
        pytest.skip(f"Bandai-Namco set 2 not unpacked under {data_cache()}")
    return files[0]


@pytest.fixture
def bandai_wave_bvh():
    files = sorted(glob.glob(os.path.join(data_cache(), "bandai-namco-2", "*", "data",
                                          "*_wave-right-hand_normal_00*.bvh")))
    if not files:
        pytest.skip(f"Bandai-Namco set 2 not unpacked under {data_cache()}")
    return files[0]


@pytest.fixture
def addon():
    """Factory scene + the add-on enabled; disabled again afterwards."""
    import addon_utils
    bpy.ops.wm.read_factory_settings(use_empty=False)
    module = addon_utils.enable(ADDON, default_set=True, handle_error=None)
    assert module is not None, "the add-on failed to enable"
    # A scene at the model's 20 fps: keyed frames compare one to one with the model's (the tests
    # of other scene rates set theirs).
    bpy.context.scene.render.fps, bpy.context.scene.render.fps_base = 20, 1.0
    yield module
    addon_utils.disable(ADDON, default_set=True)


@pytest.fixture
def model_path():
    import sinc
    path = sinc.default_model_path()
    assert path is not None and path.is_file(), "the shipped default model is missing"
    return str(path)


def scene_snapshot():
    """What a failed operator must leave untouched."""
    return (sorted(o.name for o in bpy.data.objects), sorted(a.name for a in bpy.data.actions),
            sorted(m.name for m in bpy.data.meshes), sorted(a.name for a in bpy.data.armatures),
            sorted(c.name for c in bpy.data.collections))
