#!/usr/bin/env python3
"""Checks a run folder's model with readers that are not ours, and its metrics.

  check_model_files.py RUN_DIR [--chamfer MM] [--hausdorff MM] [--volume PCT] [--js DIR]

- model.stl through admesh: one part, no disconnected facets, no backwards edges, no
  normals to fix, and its volume equal to metrics.json's model volume;
- model.obj, model.ply, model.glb through the assimp command line: the same face count;
- model.glb through the Khronos glTF validator (node, in --js DIR): no errors;
- metrics.json: watertight, and within the given bounds.
Prints one line per check; exits 1 on the first failure.
"""
import argparse
import json
import os
import re
import subprocess
import sys


def fail(message):
    print("check_model_files: FAILED: " + message)
    sys.exit(1)


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


def number(pattern, text, what):
    match = re.search(pattern, text)
    if not match:
        fail(f"{what}: no match for {pattern!r} in:\n{text}")
    return float(match.group(1))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("run_dir")
    parser.add_argument("--chamfer", type=float)
    parser.add_argument("--hausdorff", type=float)
    parser.add_argument("--volume", type=float)
    parser.add_argument("--js", help="folder with node_modules/gltf-validator")
    args = parser.parse_args()
    d = args.run_dir
    with open(os.path.join(d, "metrics.json")) as f:
        metrics = json.load(f)

    rc, out = run(["admesh", os.path.join(d, "model.stl")])
    if rc != 0:
        fail("admesh: exit %d\n%s" % (rc, out))
    parts = number(r"Number of parts\s*:\s*(\d+)", out, "admesh")
    disconnected = number(r"Total disconnected facets\s*:\s*(\d+)", out, "admesh")
    backwards = number(r"Backwards edges\s*:\s*(\d+)", out, "admesh")
    normals = number(r"Normals fixed\s*:\s*(\d+)", out, "admesh")
    volume = number(r"Volume\s*:\s*([-0-9.eE+]+)", out, "admesh")
    facets = number(r"Number of facets\s*:\s*(\d+)", out, "admesh")
    if (parts, disconnected, backwards, normals) != (1, 0, 0, 0):
        fail(f"admesh: {parts:g} parts, {disconnected:g} disconnected facets, "
             f"{backwards:g} backwards edges, {normals:g} normals fixed")
    model_mm3 = metrics["model_volume_ml"] * 1000.0
    if abs(volume - model_mm3) > 1e-4 * model_mm3:
        fail(f"admesh volume {volume} mm^3, metrics.json {model_mm3} mm^3")
    print(f"check_model_files: admesh model.stl: 1 part, {facets:g} facets, closed, "
          f"volume {volume:.0f} mm^3")

    for ext in ("obj", "ply", "glb"):
        rc, out = run(["assimp", "info", os.path.join(d, "model." + ext)])
        if rc != 0:
            fail(f"assimp info model.{ext}: exit {rc}\n{out}")
        faces = number(r"Faces:\s*(\d+)", out, "assimp " + ext)
        if faces != facets:
            fail(f"assimp model.{ext}: {faces:g} faces, the STL has {facets:g}")
        print(f"check_model_files: assimp model.{ext}: {faces:g} faces")

    if args.js:
        rc, out = run(["node", os.path.join(args.js, "validate_gltf.mjs"),
                       os.path.join(d, "model.glb")])
        print("check_model_files: glTF validator: " + out.strip())
        if rc != 0:
            fail("the glTF validator found errors")

    if not metrics["watertight"]:
        fail("metrics.json: not watertight")
    for key, bound in (("chamfer_mm", args.chamfer), ("hausdorff_mm", args.hausdorff)):
        if bound is not None and not metrics[key] <= bound:
            fail(f"{key} {metrics[key]} > {bound}")
    if args.volume is not None and not abs(metrics["volume_error_pct"]) <= args.volume:
        fail(f"volume_error_pct {metrics['volume_error_pct']} beyond {args.volume}")
    print("check_model_files: metrics: watertight, chamfer %.3f mm, hausdorff %.3f mm, "
          "p95 %.3f mm, volume error %.3f %%" % (metrics["chamfer_mm"], metrics["hausdorff_mm"],
                                                metrics["p95_mm"], metrics["volume_error_pct"]))


if __name__ == "__main__":
    main()
