#!/usr/bin/env python3
"""Writes the sketch replay scripts in scenes/scripts/sketch/ (the thesis's Figures 3.1-3.8 as strokes in
pixel coordinates of an explicit camera, and the large tree of `sylva bench sketch`). The scripts are
committed; run this only to change them: python3 tests/sketch/make_scripts.py"""
import json, math, os

OUT = os.path.join(os.path.dirname(__file__), "..", "..", "scenes", "scripts", "sketch")
FRONT = {"position": [0, 3, -12], "target": [0, 3, 0], "fovY": 50, "width": 1280, "height": 720}
SIDE = {"position": [12, 3, 0], "target": [0, 3, 0], "fovY": 50, "width": 1280, "height": 720}


def line(a, b, n=8):
    return [[round(a[0] + (b[0] - a[0]) * i / (n - 1), 2), round(a[1] + (b[1] - a[1]) * i / (n - 1), 2)] for i in range(n)]


def branch(base, angle, length, w0=12, w1=4, cam=FRONT, tree=1):
    """Two outlines of a straight tapering branch leaving `base` (pixels) at `angle` degrees (0: right,
    90: up on screen)."""
    a = math.radians(angle)
    d = (math.cos(a), -math.sin(a))
    n = (-d[1], d[0])
    tip = (base[0] + d[0] * length, base[1] + d[1] * length)
    left = line((base[0] + n[0] * w0 / 2, base[1] + n[1] * w0 / 2), (tip[0] + n[0] * w1 / 2, tip[1] + n[1] * w1 / 2))
    right = line((base[0] - n[0] * w0 / 2, base[1] - n[1] * w0 / 2), (tip[0] - n[0] * w1 / 2, tip[1] - n[1] * w1 / 2))
    return {"op": "sketchBranch", "tree": tree, "camera": cam, "left": left, "right": right}


def trunk(tree=1):
    return {"op": "sketchBranch", "tree": tree, "camera": FRONT,
            "left": line((625, 553), (634, 200), 12), "right": line((655, 553), (646, 200), 12)}


def first_sketch(grandchildren=False):
    """Fig. 3.1 (a)-(c): a trunk and five branches, three on the right and two on the left."""
    cmds = [{"op": "addTree", "tree": {"id": 1, "position": [0, 0], "sketch": {}}}, trunk()]
    for y, length in [(470, 150), (400, 120), (330, 90)]:
        cmds.append(branch((640, y), 30, length))
    for y, length in [(430, 140), (360, 110)]:
        cmds.append(branch((640, y), 150, length))
    if grandchildren:  # on branch 1 (the lowest right one): near its base and near its tip
        cmds.append(branch((672, 451), 80, 45, 6, 2))
        cmds.append(branch((744, 410), 70, 40, 6, 2))
    return cmds


def script(name, cmds):
    with open(os.path.join(OUT, name), "w") as f:
        json.dump({"format": "sylva-script", "version": 1, "commands": cmds}, f, indent=1)
        f.write("\n")


def lobed_leaf(n=24):
    """A closed leaf outline in pixels, stalk first (bottom, y = 600), tip at y = 300: up the right
    side and down the left, half-width 60 sin(pi u)^0.7 with three shallow lobes."""
    right, left = [], []
    for i in range(1, n):
        u = i / n
        w = 60 * math.sin(math.pi * u) ** 0.7 * (0.7 + 0.3 * abs(math.cos(3 * math.pi * u)))
        right.append([round(640 + w, 2), round(600 - 300 * u, 2)])
        left.append([round(640 - w, 2), round(600 - 300 * u, 2)])
    return [[640, 600]] + right + [[640, 300]] + left[::-1]


def lasso(x0, y0, x1, y1):
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def main():
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "canvas.json"), "w") as f:
        json.dump({"format": "sylva-scene", "version": 1, "seed": 7, "terrain": {"size": [40, 40]},
                   "cameras": [{"name": "front", "position": FRONT["position"], "target": FRONT["target"], "fovY": 50},
                               {"name": "side", "position": SIDE["position"], "target": SIDE["target"], "fovY": 50}]},
                  f, indent=1)
        f.write("\n")
    spread = {"op": "spread", "tree": 1}
    script("fig3_1.json", first_sketch() + [spread])
    script("fig3_1_thesis.json", first_sketch() + [{"op": "spread", "tree": 1, "rule": "thesis"}])
    # Fig. 3.2: after rotating, a branch drawn from the trunk lies in the plane of the new screen.
    script("fig3_2.json", first_sketch() + [spread, branch((640, 300), 20, 120, cam=SIDE)])
    # Fig. 3.3: a stroke crossing branch 1 once cuts it (its tip child goes); a zigzag over branch 4 erases it.
    cut = {"op": "stroke", "tree": 1, "camera": FRONT, "points": line((705, 400), (705, 470), 6)}
    erase = {"op": "stroke", "tree": 1, "camera": FRONT,
             "points": [[560, 370], [575, 420], [590, 370], [605, 420]]}
    script("fig3_3.json", first_sketch(grandchildren=True) + [spread, cut, erase])
    # Figs. 3.4-3.6: predict on the trunk, pick one, predict again, then cycle through the eight shapes.
    predict = {"op": "predict", "tree": 1, "branch": 0}
    script("fig3_4.json", first_sketch() + [spread, predict,
                                            {"op": "pick", "tree": 1, "lasso": lasso(0, 0, 1280, 720), "camera": FRONT}])
    script("fig3_5.json", first_sketch() + [spread, predict, {"op": "pick", "tree": 1, "branches": [7]}])
    script("fig3_6.json", first_sketch() + [spread] + [predict] * 9)
    # Fig. 3.8: predict on a child, lasso its predictions, propagate its state to its siblings.
    fig3_8 = first_sketch() + [spread, {"op": "predict", "tree": 1, "branch": 1},
                               {"op": "pick", "tree": 1, "lasso": lasso(0, 0, 1280, 720), "camera": FRONT},
                               {"op": "propagate", "tree": 1, "branch": 1},
                               {"op": "sketchLeaves", "tree": 1, "color": [0.25, 0.5, 0.15]}]
    script("fig3_8.json", fig3_8)
    # What the thesis's users asked for (Ch. 5): a fine branch from one stroke, and an envelope drawn
    # around the tree that rescales its limbs to fit.
    twig = {"op": "sketchTwig", "tree": 1, "camera": FRONT, "points": line((700, 436), (760, 380), 8)}
    envelope = {"op": "envelope", "tree": 1, "camera": FRONT,
                "points": [[640, 150], [900, 250], [900, 560], [380, 560], [380, 250]]}
    script("wishes.json", first_sketch() + [twig, spread, envelope])
    # Both methods on one tree: the first sketch, spread, and a stacked growth volume (tree-local metres)
    # around the upper limbs; the trunk is 5.5 m tall and the lowest limb ends below the volume. The
    # crown grows from the trunk and the limbs whose tips are inside it.
    crown = {"name": "crown", "cb": [0, 2.6, 0], "ct": [0, 6.6, 0], "wb": 5.0, "wt": 1.2}
    script("both_methods.json", first_sketch() + [spread, {"op": "addVolume", "tree": 1, "volume": crown}])
    # A leaf shape drawn once (the thesis's users' wish, Ch. 5): one closed stroke, started at the stalk,
    # that every leaf of the Fig. 3.8 tree takes: a broad blade with three lobes a side.
    script("leaf_shape.json", json.loads(json.dumps(fig3_8)) + [{"op": "sketchLeafShape", "tree": 1, "points": lobed_leaf()}])
    script("large_tree.json", large_tree())


class Topology:
    """Branch ids as the sketch operations hand them out (ids only; geometry is the C++ side's)."""

    def __init__(self, count):
        self.parent = {0: None}
        self.kind = {0: "sketched"}
        for i in range(1, count):
            self.parent[i], self.kind[i] = 0, "sketched"
        self.next = count

    def children(self, b, predicted=None):
        return [c for c in sorted(self.parent) if self.parent[c] == b and
                (predicted is None or (self.kind[c] == "predicted") == predicted)]

    def remove(self, b):
        for c in self.children(b):
            self.remove(c)
        del self.parent[b], self.kind[b]

    def add(self, parent, kind):
        self.parent[self.next], self.kind[self.next] = parent, kind
        self.next += 1
        return self.next - 1

    def predict(self, b):
        for c in [c for c in self.parent if self.kind.get(c) == "predicted"]:
            if c in self.parent:
                self.remove(c)
        return [self.add(b, "predicted") for _ in range(max(3, len(self.children(b, False))))]

    def pick_all(self):
        for c in self.kind:
            if self.kind[c] == "predicted":
                self.kind[c] = "picked"

    def copy(self, src, parent):
        new = self.add(parent, "predicted" if self.kind[src] == "predicted" else "picked")
        for c in self.children(src):
            self.copy(c, new)

    def propagate(self, b):
        copied = self.children(b, False) or self.children(b)
        siblings = [s for s in self.children(self.parent[b], False) if s != b]
        for s in siblings:
            for c in self.children(s):
                self.remove(c)
        for s in siblings:
            for c in copied:
                self.copy(c, s)


def large_tree():
    """The benchmark tree, about the thesis's largest (7,849 branches): the first sketch, then rounds of
    prediction, picking and propagation: 15 limbs, each with 24 children, each of those with 21 below."""
    t = Topology(6)
    cmds = first_sketch() + [{"op": "spread", "tree": 1}]
    everything = {"op": "pick", "tree": 1, "lasso": lasso(-100000, -100000, 100000, 100000), "camera": FRONT}

    def predict(b):
        cmds.append({"op": "predict", "tree": 1, "branch": b})
        return t.predict(b)

    def pick_all():
        cmds.append(everything)
        t.pick_all()

    def propagate(b):
        cmds.append({"op": "propagate", "tree": 1, "branch": b})
        t.propagate(b)

    predict(0)
    pick_all()
    ids = predict(0)
    cmds.append({"op": "pick", "tree": 1, "branches": ids[:5]})
    for c in ids[:5]:
        t.kind[c] = "picked"
    for _ in range(4):
        predict(1)
        pick_all()
    c = t.children(1, False)[0]
    predict(c)
    pick_all()
    g = t.children(c, False)[0]
    for _ in range(2):
        predict(g)
        pick_all()
    propagate(g)
    propagate(c)
    propagate(1)
    print("large_tree.json:", len(t.parent), "branches")
    return cmds


if __name__ == "__main__":
    main()
