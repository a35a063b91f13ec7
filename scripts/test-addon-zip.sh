#!/usr/bin/env bash
# Installs the add-on zip into a clean, temporary Blender user folder and checks it works
# there with nothing from the source tree on the Python path.
#   scripts/test-addon-zip.sh [ZIP]      (default out/sinc_blender.zip)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ZIP="$(realpath "${1:-$ROOT/out/sinc_blender.zip}")"
USER_DIR="$(mktemp -d)"
trap 'rm -rf "$USER_DIR"' EXIT
export BLENDER_USER_SCRIPTS="$USER_DIR/scripts" BLENDER_USER_CONFIG="$USER_DIR/config"
unset PYTHONPATH SINC_MODELS_DIR
cd "$USER_DIR"
SINC_ZIP="$ZIP" SINC_DATA_CACHE="${SINC_DATA_CACHE:-$ROOT/build/data-cache}" \
  blender -b --factory-startup --python-exit-code 1 --python-expr '
import bpy, addon_utils, glob, os, sys
zip_path = os.environ["SINC_ZIP"]
bpy.ops.preferences.addon_install(filepath=zip_path)
mod = addon_utils.enable("sinc_blender", default_set=True, handle_error=None)
assert mod is not None, "the installed add-on did not enable"
import sinc
where = os.path.dirname(sinc.__file__)
assert where.startswith(os.environ["BLENDER_USER_SCRIPTS"]), f"sinc came from {where}, not the zip"
print("installed sinc from", where, "models", os.environ.get("SINC_MODELS_DIR"))
print("labeler:", sinc.label_parts("wave with the right hand"))
files = sorted(glob.glob(os.path.join(os.environ["SINC_DATA_CACHE"], "bandai-namco-2/*/data/*_walk_normal_001.bvh")))
if files:
    assert bpy.ops.sinc.import_motion(filepath=files[0], fps=20) == {"FINISHED"}
    print("imported", files[0])
model = sinc.default_model_path()
if model is not None and model.is_file():
    scene = bpy.context.scene.sinc
    bpy.ops.sinc.action_add(text="walk in a circle")
    bpy.ops.sinc.action_add(text="wave with the right hand")
    scene.seconds = 2.0
    assert bpy.ops.sinc.generate() == {"FINISHED"}
    print("generated with", model)
    # the default character, the skinned mannequin, comes from the zip too
    assert sinc.default_character_path().startswith(os.environ["BLENDER_USER_SCRIPTS"]), sinc.default_character_path()
    assert any(o.get("sinc_character") for o in bpy.data.objects), "no mannequin after Generate"
    print("mannequin from", sinc.default_character_path())
else:
    print("no default model in the zip: Generate not checked")
torch_libs = sorted({l.split()[-1] for l in open("/proc/self/maps") if "libtorch_cpu" in l})
print("libtorch_cpu loaded from", torch_libs)
print("ADDON ZIP OK")
'
