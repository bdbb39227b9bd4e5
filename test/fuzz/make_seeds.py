#!/usr/bin/env python3
"""Writes the fuzz targets' seed inputs into test/fuzz/corpus/<target>/seed_*
from the shipped files (issue 16 item 1). libFuzzer grows each corpus from
them; its own files (40 hex digits, the input's SHA-1) sit beside the seeds.

  test/fuzz/make_seeds.py            # from the repository root

Deterministic: the same tree gives the same seeds.
"""
import glob
import os
import random
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CORPUS = os.path.join(ROOT, "test", "fuzz", "corpus")


def read(path, mode="r"):
    with open(os.path.join(ROOT, path), mode) as f:
        return f.read()


def put(target, name, data):
    folder = os.path.join(CORPUS, target)
    os.makedirs(folder, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(folder, "seed_" + name), "wb") as f:
        f.write(data)


def pddl_seeds():
    for dom in sorted(glob.glob(os.path.join(ROOT, "pddl", "*", "domain.pddl")) +
                      glob.glob(os.path.join(ROOT, "test", "data", "pddl", "*", "domain.pddl"))):
        folder = os.path.dirname(dom)
        name = os.path.basename(folder)
        problems = sorted(glob.glob(os.path.join(folder, "problems", "*.pddl")) +
                          [p for p in glob.glob(os.path.join(folder, "*.pddl")) if p != dom])
        text = open(dom).read()
        put("pddl", name + "_domain", text)
        for p in problems[:4]:
            put("pddl", name + "_" + os.path.basename(p)[:-5], text + "\n;;;; problem\n" + open(p).read())
    data = os.path.join(ROOT, "test", "data", "pddl")
    office = read("pddl/office/domain.pddl")
    for f in sorted(glob.glob(os.path.join(data, "*.pddl"))):
        base = os.path.basename(f)[:-5]
        text = open(f).read()
        if "(problem" in text:
            dom = read("test/data/pddl/tiny_domain.pddl") if base.startswith("tiny") else office
            if base.startswith("temporal"):
                dom = read("test/data/pddl/temporal_domain.pddl")
            put("pddl", base, dom + "\n;;;; problem\n" + text)
        else:
            put("pddl", base, text)
    for f in sorted(glob.glob(os.path.join(data, "lenient", "*_domain.pddl"))):
        stem = os.path.basename(f)[: -len("_domain.pddl")]
        problem = os.path.join(data, "lenient", stem + "_problem.pddl")
        text = open(f).read()
        if os.path.exists(problem):
            text += "\n;;;; problem\n" + open(problem).read()
        put("pddl", "lenient_" + stem, text)


def plan_seeds():
    for f in sorted(glob.glob(os.path.join(ROOT, "test", "data", "pddl", "*.plan"))):
        put("plan", os.path.basename(f)[:-5], open(f).read())
    put("plan", "classical", "(goto_region r s c2)\n(collect_document r c2)\n")
    put("plan", "comments", "; a plan\n0: (goto_region r s c1) [10] ; cost 10\n; Cost: 10\n")


def pgm(width, height, pixels):
    return b"P5\n%d %d\n255\n" % (width, height) + bytes(pixels)


def downsampled(path, factor):
    raw = read(path, "rb")
    m = re.match(rb"P5\s+(\d+)\s+(\d+)\s+(\d+)\s", raw)
    w, h = int(m.group(1)), int(m.group(2))
    px = raw[m.end():]
    W, H = w // factor, h // factor
    out = []
    for r in range(H):
        for c in range(W):
            block = [px[(r * factor + i) * w + c * factor + j] for i in range(factor) for j in range(factor)]
            out.append(min(block))  # any occupied cell keeps the coarse cell occupied
    return pgm(W, H, out)


def world_seeds():
    for name in ("office", "corridor", "willow"):
        world = read("config/worlds/%s.yaml" % name)
        factor = 5  # 0.05 m -> 0.25 m cells: a 14 KB image instead of 360 KB
        world = re.sub(r"(\n  resolution:) *[0-9.]+", r"\1 0.25", world, count=1)
        world = re.sub(r"(\n  yaml:) *\S+", r"\1 map.yaml", world, count=1)
        map_yaml = re.sub(r"image: *\S+", "image: map.pgm", read("maps/%s.yaml" % name))
        map_yaml = re.sub(r"resolution: *[0-9.]+", "resolution: 0.25", map_yaml)
        image = downsampled("maps/%s.pgm" % name, factor)
        put("world", name, world.encode() + b"\n#### map.yaml\n" + map_yaml.encode() + b"\n#### map.pgm\n" + image)
    # Small hand-made worlds: a 4 x 3 m room.
    room = ("name: room\nmap:\n  width: 4.0\n  height: 3.0\n  resolution: 0.5\n  yaml: map.yaml\n"
            "robot:\n  radius: 0.18\n  start: [1.0, 1.0, 0.0]\n  start_covariance: [0.01, 0.01, 0.001]\n"
            "regions:\n  - {name: s, kind: start, box: [0.5, 0.5, 1.5, 1.5]}\n"
            "  - {name: g, kind: cubicle, box: [2.5, 1.5, 3.5, 2.5]}\n")
    map_yaml = "image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
    px = [254] * 48
    put("world", "room", room + "\n#### map.yaml\n" + map_yaml + "\n#### map.pgm\n" + pgm(8, 6, px).decode("latin-1"))


def options_seeds():
    files = ["config/belief.yaml", "config/belief_prm.yaml", "config/sim.yaml", "config/camera.yaml",
             "config/path_follower.yaml", "config/calibration/simulator.yaml",
             "pddl/office/tables/office.yaml", "pddl/corridor/tables/corridor.yaml",
             "test/data/pddl/office_small_table.yaml"]
    for f in files:
        put("options", os.path.basename(os.path.dirname(f)) + "_" + os.path.basename(f)[:-5], read(f))
    put("options", "belief_prm_overrides", read("config/belief_prm.yaml") +
        "\n#### overrides\ndensity=2\ncost_mode=petlon\nseed=3\nobservation.range_max=4\n")


def plan_request_seeds():
    rng = random.Random(16)
    for i in range(24):
        put("plan_request", "random_%02d" % i, bytes(rng.randrange(256) for _ in range(rng.choice([16, 64, 256]))))


if __name__ == "__main__":
    pddl_seeds()
    plan_seeds()
    world_seeds()
    options_seeds()
    plan_request_seeds()
