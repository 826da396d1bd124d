#!/usr/bin/env python3
"""Writes the access (spec rule 6) and keep-out cases of the bad-input corpus from the example device.
Run from anywhere: python3 tests/bad_input/make_access_keepout_cases.py"""
import copy
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
BASE = json.load(open(os.path.join(HERE, "..", "..", "assets", "devices", "example-n8.device.json")))
PORT = {"min": [-4, 26.338, 5], "max": [4, 30, 12], "role": "port"}


def with_port(access):
    d = copy.deepcopy(BASE)
    d["components"][0]["boxes"].append(dict(PORT, access=access))
    return d


def with_keepouts(keepouts):
    d = copy.deepcopy(BASE)
    d["enclosure"]["keepouts"] = keepouts
    return d


def box(lo, hi):
    return [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]


CASES = {
    "access-diagonal-dir": with_port({"dir": [1, 1, 0]}),
    "access-zero-dir": with_port({"dir": [0, 0, 0]}),
    "access-not-object": with_port(True),
    "access-negative-clearance": with_port({"dir": [0, 1, 0], "clearance": -1}),
    "access-negative-reach": with_port({"dir": [0, 1, 0], "reach": -0.5}),
    "access-nan-reach": with_port({"dir": [0, 1, 0], "reach": "NAN_HERE"}),
    "keepout-not-object": with_keepouts([[1, 2, 3]]),
    "keepout-3-points": with_keepouts([{"hull": [[0, 0, -5], [30, 0, -5], [0, 30, -5]]}]),
    "keepout-flat": with_keepouts([{"hull": [[0, 0, 10], [30, 0, 10], [0, 30, 10], [30, 30, 10], [15, 15, 10]]}]),
    # near-flat: within 1e-3 mm of z = 10 (core/model/enclosure.h, kMinKeepoutWidth)
    "keepout-thin": with_keepouts([{"hull": [[0, 0, 10], [30, 0, 10.001], [0, 30, 10.0006], [30, 30, 10.0003],
                                             [15, 15, 10.0009], [5, 22, 10]]}]),
    "keepout-outside": with_keepouts([{"hull": box([100, 100, 0], [150, 150, 50])}]),
}
body = copy.deepcopy(BASE)
body["components"][0]["boxes"][0]["access"] = {"dir": [0, 0, 1]}
CASES["access-on-body-box"] = body

for name, dev in CASES.items():
    text = json.dumps(dev).replace('"NAN_HERE"', "NaN")
    with open(os.path.join(HERE, name + ".device.json"), "w") as f:
        f.write(text + "\n")
    print(name)
