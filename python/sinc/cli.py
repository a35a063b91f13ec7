"""The `sinc` command line (also `python3 -m sinc`).

    sinc generate "walk in a circle" "wave with the right hand" --seconds 5 --samples 3 --out out/walk_wave
    sinc label "wave with the right hand" "raise the left hand"
    sinc compose walk.bvh wave.npz --parts-a walk --parts-b right_arm --out both.bvh
    sinc data build --shared ../shared/data            sinc data summary DATASET
    sinc train --data DATASET --out models/mine --max-minutes 60
    sinc eval ...                                       (runs the native sinc-eval tool)

Exit status: 0 success, 1 a failure (bad input, corrupt file, missing model: one line on
stderr), 2 a usage error, 130 interrupted.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

EXIT_OK, EXIT_FAILURE, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130


class Progress:
    """A one-line progress bar on stderr (silent when stderr is not a terminal, except the end)."""

    def __init__(self, label: str, enabled: bool = True):
        self.label, self.enabled = label, enabled
        self.tty = sys.stderr.isatty()
        self.start = time.monotonic()
        self.last = 0.0

    def update(self, done: float, total: float, extra: str = "") -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        finished = total > 0 and done >= total
        if not finished and now - self.last < (0.2 if self.tty else 10.0):
            return
        self.last = now
        frac = min(1.0, done / total) if total > 0 else 0.0
        bar = "#" * int(frac * 30)
        line = f"{self.label} [{bar:<30}] {frac * 100:5.1f}% {now - self.start:6.0f}s {extra}"
        sys.stderr.write(("\r" + line) if self.tty else (line + "\n"))
        if finished and self.tty:
            sys.stderr.write("\n")
        sys.stderr.flush()


def _parts_arg(value: str | None):
    """'right_arm,torso' -> list of names; anything else is an action text for the labeler."""
    if value is None:
        return None
    import sinc
    names = [v.strip() for v in value.split(",") if v.strip()]
    if names and all(n.replace("-", "_").replace(" ", "_").lower() in sinc.PART_NAMES for n in names):
        return names
    return value


def _numbered(path: Path, count: int, index: int) -> Path:
    return path if count == 1 else path.with_name(f"{path.stem}_{index + 1}{path.suffix}")


KINDS = ("npz", "bvh", "png", "glb")


def _generate_outputs(args, count: int, index: int) -> list[tuple[str, Path]]:
    """(kind, path) pairs for sample `index`: --npz/--bvh/--png/--glb name files; --out is a file
    when it ends in .npz/.bvh/.png/.glb/.gltf, else a prefix for every --format."""
    import sinc
    outputs = [(kind, Path(getattr(args, kind))) for kind in KINDS if getattr(args, kind, None)]
    out = Path(args.out) if args.out else None
    if out is not None and out.suffix.lower() in (".npz", ".bvh", ".png", ".glb", ".gltf"):
        outputs.append(("glb" if out.suffix.lower() == ".gltf" else out.suffix.lower()[1:], out))
    elif out is not None or not outputs:
        prefix = out or Path("sinc-motion")
        for kind in (f.strip() for f in args.format.split(",") if f.strip()):
            if kind not in KINDS:
                raise sinc.SincError(f"--format: unknown format '{kind}' (use npz, bvh, png, glb)")
            outputs.append((kind, prefix.with_name(prefix.name + "." + kind)))
    return [(kind, _numbered(path, count, index)) for kind, path in outputs]


def _json_arg(value: str | None, flag: str):
    """A flag's JSON: inline, or a file holding it."""
    import sinc
    if not value:
        return None
    text = Path(value).read_text() if Path(value).is_file() else value
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise sinc.SincError(f"{flag}: not JSON, nor a JSON file ({exc})") from None


def _path_arg(value: str | None):
    """--path "x,y x,y ..." (metres), or JSON [[x, y], ...] inline or in a file."""
    import sinc
    if not value:
        return None
    stripped = value.strip()
    if stripped.startswith("[") or Path(value).is_file():
        return _json_arg(value, "--path")
    try:
        return [[float(c) for c in point.split(",")] for point in stripped.replace(";", " ").split()]
    except ValueError:
        raise sinc.SincError(f"--path: expected \"x,y x,y ...\" in metres, got {value!r}") from None


def cmd_generate(args) -> int:
    import sinc
    model = sinc.load_model(args.model) if args.model else sinc.load_model()
    if args.threads:
        sinc._native.set_num_threads(args.threads)
    t0 = time.perf_counter()
    motions = sinc.generate(args.actions, seconds=args.seconds, samples=args.samples, seed=args.seed,
                            method=args.method, model=model, mean=args.mean, foot_lock=not args.no_foot_lock,
                            temperature=args.temperature, allow_unknown=args.allow_unknown,
                            parts=[_split_commas(p) for p in args.parts.split(";")] if args.parts else None,
                            path=_path_arg(args.path), waypoints=_json_arg(args.waypoints, "--waypoints"),
                            targets=_json_arg(args.targets, "--targets"), keys=_json_arg(args.keys, "--keys"),
                            key_method=args.key_method)
    elapsed = time.perf_counter() - t0
    _write_outputs(args, motions, lambda m, path: sinc.write_png_strip(m, path, title=m.text))
    print(f"generated {len(motions)} x {motions[0].frames} frames at {motions[0].fps:g} fps in {elapsed:.2f} s: "
          f"{motions[0].text}", file=sys.stderr)
    return EXIT_OK


def _write_outputs(args, motions, write_strip) -> None:
    import sinc
    for i, m in enumerate(motions):
        for kind, path in _generate_outputs(args, len(motions), i):
            path.parent.mkdir(parents=True, exist_ok=True)
            if kind == "npz":
                m.save_npz(path)
            elif kind == "bvh":
                m.save_bvh(path)
            elif kind == "glb":
                sinc.write_gltf(m, path, getattr(args, "character", None))
            else:
                write_strip(m, path)
            print(path)


def cmd_timeline(args) -> int:
    import sinc
    entries, options = sinc.load_timeline(args.file)
    model = sinc.load_model(args.model) if args.model else sinc.load_model()
    sinc._native.set_num_threads(args.threads)
    t0 = time.perf_counter()
    motions = sinc.generate_timeline(entries, seconds=args.seconds or options.get("seconds"),
                                     samples=args.samples or options.get("samples", 1),
                                     seed=options.get("seed", 0) if args.seed is None else args.seed, model=model,
                                     foot_lock=not args.no_foot_lock, blend_seconds=options.get("blend_seconds"),
                                     allow_unknown=args.allow_unknown)
    elapsed = time.perf_counter() - t0
    _write_outputs(args, motions, lambda m, path: sinc.write_timeline_strip(m, path, title=os.path.basename(args.file)))
    print(f"timeline: {len(entries)} entries, {len(motions[0].intervals)} intervals, {motions[0].frames} frames at "
          f"{motions[0].fps:g} fps in {elapsed:.2f} s", file=sys.stderr)
    return EXIT_OK


def cmd_label(args) -> int:
    import sinc
    results = {text: sinc.label_parts(text) for text in args.texts}
    if args.json:
        print(json.dumps(results, indent=2))
    else:
        for text, parts in results.items():
            chosen = sinc.involved_parts(parts)
            scores = " ".join(f"{name} {parts[name]:.2f}" for name in sinc.PART_NAMES)
            print(f"{text}: {', '.join(chosen) if chosen else '(none)'}   [{scores}]")
    return EXIT_OK


def cmd_compose(args) -> int:
    import sinc
    a, b = sinc.load(args.a), sinc.load(args.b)
    if args.fps:
        a, b = a.resample(args.fps), b.resample(args.fps)
    out = sinc.compose(a, b, _parts_arg(args.parts_a), _parts_arg(args.parts_b), trim=args.trim)
    path = Path(args.out)
    if path.suffix.lower() == ".npz":
        out.save_npz(path)
    elif path.suffix.lower() == ".bvh":
        out.save_bvh(path)
    else:
        raise sinc.SincError(f"--out: '{path}' must end in .npz or .bvh")
    info = out.compose_info
    names = lambda d: ",".join(k for k, v in d.items() if v) or "-"  # noqa: E731
    print(f"{path}: base parts {names(info['base_parts'])}, overlay parts {names(info['overlay_parts'])}"
          f"{' (inputs swapped)' if info['swapped'] else ''}, {out.frames} frames", file=sys.stderr)
    return EXIT_OK


def _unpack(shared: Path, cache: Path, name: str, quiet: bool) -> None:
    import sinc
    target = cache / name
    if target.is_dir():
        return
    archive = shared / f"{name}.tar.xz"
    if not archive.is_file():
        raise sinc.SincError(f"archive '{archive}' not found and '{target}' is not unpacked yet (use --shared DIR)")
    partial = cache / f"{name}.partial"
    shutil.rmtree(partial, ignore_errors=True)
    partial.mkdir(parents=True)
    if not quiet:
        print(f"unpacking {archive} -> {target}", file=sys.stderr)
    rc = subprocess.call(["tar", "-xJf", str(archive), "-C", str(partial)])
    if rc != 0:
        shutil.rmtree(partial, ignore_errors=True)
        raise sinc.SincError(f"unpacking '{archive}' failed (tar exit status {rc})")
    partial.rename(target)


def cmd_data(args) -> int:
    import sinc
    if args.data_command == "summary":
        print(sinc._native.dataset_summary(args.file, args.labels), end="")
        return EXIT_OK
    cache = Path(args.cache or os.environ.get("SINC_DATA_CACHE") or "build/data-cache")
    datasets = [d for d in args.datasets.split(",") if d] if args.datasets else ["bandai1", "bandai2", "hdm05", "cmu", "cmuextra", "reactidle", "deepmimic", "quaternius"]
    cache.mkdir(parents=True, exist_ok=True)
    for d in datasets:
        _unpack(Path(args.shared), cache, sinc._native.dataset_archive_name(d), args.quiet)
    fps = args.fps
    out = Path(args.out) if args.out else cache / f"dataset-{fps:g}fps.bin"
    bar = Progress("loading takes", enabled=not args.quiet)
    table = sinc._native.build_dataset(str(cache), str(out), fps, datasets, args.limit, args.threads, args.seed,
                                       lambda done, total: bar.update(done, total))
    print(table, end="")
    print(f"wrote {out} ({out.stat().st_size / 2 ** 20:.1f} MiB)")
    return EXIT_OK


def _add_model_and_outputs(p, png_help: str) -> None:
    """--model, --threads and the output flags that _generate_outputs reads."""
    p.add_argument("--model", help="model checkpoint (default: the shipped model)")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--out", help="a .npz/.bvh/.png file, or a prefix for --format (default sinc-motion)")
    p.add_argument("--format", default="npz,bvh", help="formats written with a prefix --out (default npz,bvh)")
    p.add_argument("--npz", help="write the motion as AMASS .npz here")
    p.add_argument("--bvh", help="write the motion as BVH here")
    p.add_argument("--png", help=png_help)
    p.add_argument("--glb", help="write the motion on the mannequin (skinned mesh + animation) as glTF here "
                                 "(.glb, or .gltf with the buffer embedded)")
    p.add_argument("--character", help="a .sincchar character for --glb (default: the shipped CC0 mannequin)")
    p.add_argument("--allow-unknown", action="store_true",
                   help="accept an action with no known word (a generic motion) instead of failing")


def _split_commas(text: str | None) -> list[str]:
    return [t.strip() for t in (text or "").split(",") if t.strip()]


# sinc-train's options, each onto its TrainParams field (sinc._native.TrainParams): the same names
# as the native tool, so every option exists in both (tests/python/test_cli.py compares the two
# --help texts). kind: flag, int, float, str, list (comma-separated), pairs (a content-pairs file).
TRAIN_OPTIONS = [
    ("--epochs", "epochs", "int", "epochs (the run ends at the first of --epochs and --max-minutes)"),
    ("--max-minutes", "max_minutes", "float", "wall-clock budget of this run"),
    ("--batch-size", "batch_size", "int", "clips per step"),
    ("--learning-rate", "learning_rate", "float", "AdamW learning rate"),
    ("--p-synthetic", "p_synthetic", "float", "probability of a synthetic pair (default 0.5)"),
    ("--single-only", "single_only", "flag", "no synthetic pairs"),
    ("--random-compose", "random_compose", "flag", "random part sets (ablation)"),
    ("--exclude-pairs", "exclude_pairs", "pairs", "file of content pairs never composed (held out)"),
    ("--max-crop-seconds", "max_crop_seconds", "float", "longest training crop"),
    ("--crop-from-start", "crop_from_start", "flag", "crops begin at each clip's first frame"),
    ("--checkpoint-minutes", "checkpoint_minutes", "float", "checkpoint with resume state this often"),
    ("--log-every", "log_every_steps", "int", "a train.jsonl line every N steps"),
    ("--text-recon", "text_recon", "str", "full, encoder, off or latent (how the text reaches the decoder)"),
    ("--motion-latent", "motion_latent", "str", "the motion branch decodes a posterior sample or its mean"),
    ("--contents", "train_contents", "list", "train only on these content labels"),
    ("--freeze", "frozen", "list", "leave these parts untrained: text_encoder, motion_encoder, decoder"),
    ("--normaliser-on-contents", "normalizer_on_contents", "flag", "fit the normaliser on --contents only"),
    ("--focus", "focus_contents", "list", "oversample these content labels (LABEL or LABEL:K)"),
    ("--focus-repeat", "focus_repeat", "int", "... this many times per epoch"),
    ("--content-floor", "content_floor", "int", "every content at least this many times per epoch"),
    ("--health-every", "health_every_steps", "int", "gait health line in train.jsonl every N steps (0: never)"),
    ("--geometric-weight", "geometric_weight", "float", "weight of the losses through forward kinematics"),
    ("--geometric-position-weight", "geometric_position_weight", "float", "joint-position term inside them"),
    ("--geometric-foot-weight", "geometric_foot_weight", "float", "planted-foot term inside them"),
    ("--geometric-height-weight", "geometric_height_weight", "float", "joint-height term inside them"),
    ("--geometric-root-acceleration-weight", "geometric_root_acceleration_weight", "float",
     "root-acceleration term inside them"),
    ("--geometric-root-path-weight", "geometric_root_path_weight", "float", "root-path term inside them"),
    ("--geometric-root-heading-weight", "geometric_root_heading_weight", "float", "root-heading term inside them"),
    ("--geometric-root-tilt-weight", "geometric_root_tilt_weight", "float", "root-tilt term inside them"),
    ("--geometric-velocity-weight", "geometric_velocity_weight", "float", "world joint-velocity term inside them (0.1 so far)"),
    ("--hard-clip-gamma", "hard_clip_gamma", "float", "a clip weighs (its reconstruction error / the batch's)^G"),
    ("--hard-frame-gamma", "hard_frame_gamma", "float", "a frame weighs (its error / its clip's)^G on top"),
    ("--augment-locomotion", "augment_locomotion", "flag", "walks backwards and in circles made from the walks"),
    ("--mirror", "mirror", "flag", "a left-right mirrored copy of every clip (texts, content and parts swapped)"),
    ("--time-warp", "time_warp", "float", "each view of a clip plays at a speed in [1/R, R] (1: off)"),
    ("--time-warp-contents", "time_warp_contents", "list", "the content labels --time-warp applies to (default: all); LABEL:R gives one its own reach R"),
    ("--amplitude", "amplitude", "float", "each view's body groups swing by a factor in [1/A, A] away from their first pose (1: off)"),
    ("--amplitude-contents", "amplitude_contents", "list", "the content labels --amplitude applies to (default: all)"),
    ("--delay-start", "delay_start_seconds", "float", "a view shorter than its crop holds its first pose up to S seconds first (0: off)"),
    ("--delay-start-contents", "delay_start_contents", "list", "the content labels --delay-start applies to (default: all)"),
    ("--hold-end", "hold_end_seconds", "float", "a view shorter than its crop holds its last pose up to S seconds after, in the slack the delay left (0: off)"),
    ("--hold-end-contents", "hold_end_contents", "list", "the content labels --hold-end applies to (default: all)"),
    ("--loop-gaits", "loop_gaits_seconds", "float", "short runs and walks extended to SECONDS by their own cycle"),
    ("--straight-jogs", "straight_jogs", "flag", "the data's jogs in a circle straightened (content 'jog')"),
    ("--init-from", "init_from", "str", "start from this checkpoint's weights (fresh optimiser); one with a narrower "
                                         "ff_size than --config asks is widened, computing the same"),
    ("--resume", "resume", "flag", "continue from the checkpoint folder's resume state"),
    ("--seed", "seed", "int", "data order, crops, pairing, templates, initial weights"),
    ("--device", "device", "str", "cpu or cuda"),
    # Data-parallel ranks (sinc/parallel.h); unset, each comes from torchrun's environment variable.
    ("--world-size", "parallel.world_size", "int", "data-parallel ranks (default: $WORLD_SIZE, else 1)"),
    ("--rank", "parallel.rank", "int", "this process's rank (default: $RANK); rank 0 writes"),
    ("--local-rank", "parallel.local_rank", "int", "this process's rank on its machine (default: $LOCAL_RANK)"),
    ("--master-addr", "parallel.master_addr", "str", "rank 0's host, the rendezvous (default: $MASTER_ADDR)"),
    ("--master-port", "parallel.master_port", "int", "the rendezvous port (default: $MASTER_PORT, else 29500)"),
    ("--parallel-timeout", "parallel.timeout_s", "float",
     "seconds a rank waits for the others (default: $SINC_PARALLEL_TIMEOUT, else 120)"),
]
# The environment variables the parallel options fall back to, as sinc-train reads them.
PARALLEL_ENVIRONMENT = {"parallel.world_size": "WORLD_SIZE", "parallel.rank": "RANK",
                        "parallel.local_rank": "LOCAL_RANK", "parallel.master_addr": "MASTER_ADDR",
                        "parallel.master_port": "MASTER_PORT", "parallel.timeout_s": "SINC_PARALLEL_TIMEOUT"}


def train_params_from_args(args):
    """A sinc._native.TrainParams from the parsed TRAIN_OPTIONS (unset options keep the defaults)."""
    import sinc
    p = sinc._native.TrainParams()
    p.out_dir = args.out
    for flag, field, kind, _help in TRAIN_OPTIONS:
        value = getattr(args, field)
        if value is None and field in PARALLEL_ENVIRONMENT:
            variable = PARALLEL_ENVIRONMENT[field]
            value = os.environ.get(variable)
            if value is not None:
                try:
                    value = {"int": int, "float": float, "str": str}[kind](value)
                except ValueError:
                    raise sinc.SincError(f"environment variable {variable}={value!r} is not a valid {kind} "
                                         f"(the default of {flag})") from None
        if value is None or value is False:
            continue
        if kind == "list":
            value = _split_commas(value)
        elif kind == "pairs":
            value = sinc._native.read_content_pairs(value)
        owner, _, name = field.rpartition(".")
        setattr(getattr(p, owner) if owner else p, name, value)
    return p


def cmd_train(args) -> int:
    import sinc
    if args.plot_only:  # redraw the loss curve of a (running) training, as sinc-train does
        tool = _native_tool("sinc-train")
        if tool is None:
            raise sinc.SincError("--plot-only needs the native sinc-train tool")
        return subprocess.call([tool, "--plot-only", "--out", args.out] + (["--compare", args.compare] if args.compare else []))
    if not args.data:
        raise sinc.SincError("--data: required (a dataset file from `sinc data build`)")
    params = train_params_from_args(args)
    sinc._native.set_num_threads(args.threads)
    writer = params.parallel.rank == 0  # the other ranks of a data-parallel job print nothing
    bar = Progress("training", enabled=not args.quiet and writer)

    def progress(p):
        total = p["steps_per_epoch"] * max(1, p["epochs"])
        done = p["step"]
        if args.max_minutes and args.max_minutes > 0:
            total, done = args.max_minutes * 60.0, p["elapsed_s"]
        bar.update(done, total, f"epoch {p['epoch']} loss {p['loss']['total']:.4f} {p['clips_per_s']:.1f} clips/s")
        if p["epoch_end"] and not args.quiet and writer and not bar.tty:
            print(f"epoch {p['epoch']}: val loss {p['val_loss']['total']:.4f}", file=sys.stderr)
        return True

    sinc._native.train(args.data, params, args.config, args.root_velocity or "", progress)
    if writer:
        print(f"checkpoints in {args.out}", file=sys.stderr)
    return EXIT_OK


def _native_tool(name: str) -> str | None:
    """A native tool built beside the package (in-tree build/) or on PATH."""
    here = Path(__file__).resolve().parent
    for cand in (here / "bin" / name, here.parent.parent / "build" / name):
        if cand.is_file() and os.access(cand, os.X_OK):
            return str(cand)
    return shutil.which(name)


def cmd_eval(args) -> int:
    import sinc
    tool = _native_tool("sinc-eval")
    if tool is None:
        raise sinc.SincError("sinc eval needs the native sinc-eval tool (build it: cmake --build build --target sinc-eval)")
    return subprocess.call([tool] + args.rest)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="sinc", description="SINC: text to simultaneous 3D human motion.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    g = sub.add_parser("generate", help="generate motions for simultaneous actions")
    g.add_argument("actions", nargs="+", metavar="ACTION", help='action texts, e.g. "walk in a circle"')
    g.add_argument("--seconds", type=float, default=5.0, help="duration (default 5)")
    g.add_argument("--samples", type=int, default=1, help="how many motions (default 1)")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--method", choices=("sinc", "compose", "single"), default="sinc")
    g.add_argument("--parts", help='with --method compose: each action\'s parts, ";" between actions, e.g. '
                                   '"global,left_leg,right_leg;right_arm" (default: the labeler\'s)')
    g.add_argument("--mean", action="store_true", help="use the latent mean (deterministic)")
    g.add_argument("--temperature", type=float, help="sampling noise scale (default: the model's)")
    g.add_argument("--no-foot-lock", action="store_true",
                   help="the model's raw legs (default: feet pinned where the model predicts contact)")
    g.add_argument("--path", help='a ground path walked over the clip: "x,y x,y ..." in metres, or JSON [[x, y], ...] '
                                  "(inline or a file; docs/CONTROL.md)")
    g.add_argument("--waypoints", help='ground waypoints: JSON [{"time": s, "position": [x, y]}, ...] inline or a file')
    g.add_argument("--targets", help='hands and feet held at points: JSON [{"joint": "right_wrist", "start": s, '
                                     '"end": s, "position": [x, y, z]}, ...] inline or a file')
    g.add_argument("--keys", help='key poses: JSON [{"time": s, "joints": [[x, y, z] x 22], "world": false}, ...] '
                                  "inline or a file")
    g.add_argument("--key-method", choices=("latent", "blend"), default="latent",
                   help="latent: clips up to 5 s are fitted to the keys by the model (its latent), then held; "
                        "blend: only held (default: latent)")
    _add_model_and_outputs(g, "write a PNG strip (stick figure, front and side views) here")
    g.set_defaults(run=cmd_generate)

    tl = sub.add_parser("timeline", help="generate one motion from a timeline file (actions in space and time)")
    tl.add_argument("file", help='JSON: {"entries": [{"text": ..., "start": s, "end": s, "track": n, "parts": [...]}], '
                                 '"seconds": total}')
    tl.add_argument("--seconds", type=float, help="total length (default: the file's, else the latest end)")
    tl.add_argument("--samples", type=int)
    tl.add_argument("--seed", type=int)
    tl.add_argument("--no-foot-lock", action="store_true")
    _add_model_and_outputs(tl, "write a PNG strip with the intervals and tracks here")
    tl.set_defaults(run=cmd_timeline)

    lab = sub.add_parser("label", help="which body parts actions involve")
    lab.add_argument("texts", nargs="+", metavar="TEXT")
    lab.add_argument("--json", action="store_true")
    lab.set_defaults(run=cmd_label)

    c = sub.add_parser("compose", help="composite two motion files by body parts")
    c.add_argument("a", help="base motion (.npz, .bvh, .amc)")
    c.add_argument("b", help="overlay motion")
    c.add_argument("--parts-a", required=True, help="part names (global,torso,left_arm,...) or an action text")
    c.add_argument("--parts-b", required=True, help="part names or an action text")
    c.add_argument("--trim", choices=("start", "centered"), default="start")
    c.add_argument("--fps", type=float, default=0.0, help="resample both first")
    c.add_argument("--out", required=True, help="output .npz or .bvh")
    c.set_defaults(run=cmd_compose)

    d = sub.add_parser("data", help="build or inspect the training dataset")
    dsub = d.add_subparsers(dest="data_command", metavar="build|summary")
    dsub.required = True
    db = dsub.add_parser("build", help="unpack the archives and build the dataset")
    db.add_argument("--shared", default="../shared/data", help="folder with the .tar.xz archives")
    db.add_argument("--cache", help="unpack folder (default $SINC_DATA_CACHE or build/data-cache)")
    db.add_argument("--out", help="dataset file (default <cache>/dataset-<fps>fps.bin)")
    db.add_argument("--fps", type=float, default=20.0)
    db.add_argument("--limit", type=int, default=0, help="first N takes per dataset (quick builds)")
    db.add_argument("--threads", type=int, default=2)
    db.add_argument("--datasets", help="comma list of bandai1,bandai2,hdm05,cmu,cmuextra,reactidle,deepmimic,quaternius (default: all)")
    db.add_argument("--seed", type=int, default=2023)
    db.add_argument("--quiet", action="store_true")
    ds = dsub.add_parser("summary", help="counts per dataset, split and label")
    ds.add_argument("file")
    ds.add_argument("--labels", action="store_true")
    d.set_defaults(run=cmd_data)

    t = sub.add_parser("train", help="train a model on a dataset (the options of sinc-train)")
    t.add_argument("--data", help="dataset file from `sinc data build`")
    t.add_argument("--out", required=True, help="checkpoint folder")
    t.add_argument("--config", default="default", help="default, reference or a config file")
    t.add_argument("--root-velocity", help="world or heading: the frame of the root's ground velocity")
    t.add_argument("--plot-only", action="store_true", help="redraw OUT/loss-curve.png from OUT/train.jsonl")
    t.add_argument("--compare", help="DIR2,...: with --plot-only, OUT/loss-comparison.png of OUT's run beside these")
    for flag, field, kind, help_text in TRAIN_OPTIONS:
        if kind == "flag":
            t.add_argument(flag, dest=field, action="store_true", help=help_text)
        else:
            t.add_argument(flag, dest=field, type={"int": int, "float": float}.get(kind, str), help=help_text)
    t.add_argument("--threads", type=int, default=1)
    t.add_argument("--quiet", action="store_true")
    t.set_defaults(run=cmd_train)

    e = sub.add_parser("eval", help="evaluate models (runs the native sinc-eval tool; arguments pass through)")
    e.add_argument("rest", nargs=argparse.REMAINDER)
    e.set_defaults(run=cmd_eval)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        if argv[:1] == ["eval"]:  # everything after `eval` belongs to the native tool, --help included
            args = argparse.Namespace(command="eval", run=cmd_eval, rest=argv[1:])
        else:
            args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code) if exc.code is not None else EXIT_OK
    try:
        import warnings
        import sinc

        def show_warning(message, category, filename, lineno, file=None, line=None):
            prefix = "warning" if issubclass(category, sinc.SincWarning) else category.__name__
            print(f"sinc {args.command}: {prefix}: {message}", file=sys.stderr)
        warnings.showwarning = show_warning
        try:
            return args.run(args)
        except sinc.SincError as exc:
            print(f"sinc {args.command}: error: {exc}", file=sys.stderr)
            return EXIT_FAILURE
    except KeyboardInterrupt:
        print(f"sinc {args.command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except (OSError, ValueError) as exc:
        print(f"sinc {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_FAILURE


if __name__ == "__main__":
    sys.exit(main())
