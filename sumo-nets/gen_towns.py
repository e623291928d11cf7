#!/usr/bin/env python3
"""Write the plain-XML sources of the tat-sumo towns (sumo-nets/<town>/).

Usage (from anywhere):  python3 sumo-nets/gen_towns.py [--out DIR]
(--out writes DIR/<town>/... instead of sumo-nets/<town>/...; the tests use it to check that
the committed sources are what this script writes.)

For every town this writes
    sumo-nets/<town>/<town>.nod.xml   junctions (id, x, y, type)
    sumo-nets/<town>/<town>.edg.xml   roads (type from sumo-nets/types.typ.xml, shape)
    sumo-nets/<town>/<town>.netccfg   every netconvert option of the build
The outputs are committed; the canonical build is `tat-sumo net build` (src/net/build.rs),
which runs `netconvert -c <town>.netccfg` and writes sumo-nets/<town>.net.xml. Run this
script only after editing it, then rebuild the nets and commit both.

The script is deterministic: no randomness, coordinates are computed from fixed numbers and
printed with two decimals, so the same script always writes the same bytes.

Conventions: right-hand traffic; coordinates in metres, x east, y north; normalisation of
the net offset is off, so the coordinates here are the coordinates in the .net.xml.
A two-way street is a pair of edges "<from><to>" and "<to><from>" on the same centre line
(netconvert puts each direction's lanes on the right of it). A one-way carriageway has
spreadType="center": its centre line is the middle of its lanes.
"""

import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def fmt(v):
    s = "%.2f" % v
    return "0.00" if s == "-0.00" else s


def pt(p):
    return fmt(p[0]) + "," + fmt(p[1])


def bezier(p0, p1, p2, n=12):
    """Quadratic Bezier from p0 to p2 with control point p1, n segments (n+1 points)."""
    out = []
    for i in range(n + 1):
        t = i / n
        a, b, c = (1 - t) ** 2, 2 * t * (1 - t), t * t
        out.append((a * p0[0] + b * p1[0] + c * p2[0], a * p0[1] + b * p1[1] + c * p2[1]))
    return out


def wiggle(p0, p1, amp, waves=1.0, n=10):
    """A gently curving rural road from p0 to p1: a sine offset of amplitude amp (m)."""
    dx, dy = p1[0] - p0[0], p1[1] - p0[1]
    length = math.hypot(dx, dy)
    nx, ny = -dy / length, dx / length
    out = []
    for i in range(n + 1):
        t = i / n
        o = amp * math.sin(math.pi * waves * t)
        out.append((p0[0] + dx * t + nx * o, p0[1] + dy * t + ny * o))
    return out


def rounded_rect(x0, y0, x1, y1, r, step_deg=10):
    """Counter-clockwise closed polyline of a rectangle with rounded corners (no repeat)."""
    pts = []
    corners = [((x1 - r, y0 + r), -90), ((x1 - r, y1 - r), 0), ((x0 + r, y1 - r), 90), ((x0 + r, y0 + r), 180)]
    for (cx, cy), a0 in corners:
        for k in range(0, 90 + 1, step_deg):
            a = math.radians(a0 + k)
            pts.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    return pts


def ring_path(ring, a, b):
    """The part of the closed polyline `ring` (in its own direction) from point a to point b.

    a and b must lie on the ring; the result starts at a and ends at b."""
    n = len(ring)

    def locate(p):
        best = None
        for i in range(n):
            q0, q1 = ring[i], ring[(i + 1) % n]
            dx, dy = q1[0] - q0[0], q1[1] - q0[1]
            ll = dx * dx + dy * dy
            t = max(0.0, min(1.0, ((p[0] - q0[0]) * dx + (p[1] - q0[1]) * dy) / ll))
            d = math.hypot(q0[0] + t * dx - p[0], q0[1] + t * dy - p[1])
            if best is None or d < best[0] - 1e-9:
                best = (d, i, t)
        assert best[0] < 0.01, "point %s not on ring" % (p,)
        return best[1], best[2]

    ia, ta = locate(a)
    ib, tb = locate(b)
    out = [a]
    i = ia
    if ib == ia and tb > ta:
        return [a, b]
    while True:
        i = (i + 1) % n
        out.append(ring[i])
        if i == ib:
            break
    out.append(b)
    # drop points closer than 0.5 m to their predecessor
    clean = [out[0]]
    for p in out[1:]:
        if math.hypot(p[0] - clean[-1][0], p[1] - clean[-1][1]) > 0.5:
            clean.append(p)
    if clean[-1] != b:
        clean[-1] = b
    return clean


class Town:
    def __init__(self, name, doc, options=(), expected_crossings=()):
        self.name = name
        self.doc = doc
        self.nodes = {}  # id -> (x, y, type)
        self.edges = []  # dicts
        self.roundabouts = []
        self.options = list(options)  # (section, option, value, comment)
        # pairs of edge-id prefixes whose geometric crossing is intended (bridges)
        self.expected_crossings = expected_crossings

    def node(self, nid, x, y, typ="priority"):
        assert nid not in self.nodes, nid
        self.nodes[nid] = (x, y, typ)

    def pos(self, nid):
        x, y, _ = self.nodes[nid]
        return (x, y)

    def edge(self, a, b, typ, shape=None, eid=None, **attrs):
        eid = eid or a + b
        assert all(e["id"] != eid for e in self.edges), eid
        e = {"id": eid, "from": a, "to": b, "type": typ}
        if shape is not None:
            shape = [self.pos(a)] + list(shape[1:-1]) + [self.pos(b)]
            e["shape"] = shape
        e.update(attrs)
        self.edges.append(e)
        return eid

    def road(self, a, b, typ, shape=None, **attrs):
        """A two-way street: edges a->b and b->a on one centre line."""
        self.edge(a, b, typ, shape, **attrs)
        self.edge(b, a, typ, None if shape is None else list(reversed(shape)), **attrs)

    def oneway(self, a, b, typ, shape=None, **attrs):
        return self.edge(a, b, typ, shape, spreadType="center", **attrs)

    # ---- output -------------------------------------------------------------------

    def polyline(self, e):
        return e.get("shape") or [self.pos(e["from"]), self.pos(e["to"])]

    def check_crossings(self):
        """Report edges whose centre lines cross away from a shared junction."""
        segs = []
        for e in self.edges:
            pl = self.polyline(e)
            segs.append((e, [(pl[i], pl[i + 1]) for i in range(len(pl) - 1)]))

        def inter(p, q, r, s):
            d = (q[0] - p[0]) * (s[1] - r[1]) - (q[1] - p[1]) * (s[0] - r[0])
            if abs(d) < 1e-9:
                return False
            t = ((r[0] - p[0]) * (s[1] - r[1]) - (r[1] - p[1]) * (s[0] - r[0])) / d
            u = ((r[0] - p[0]) * (q[1] - p[1]) - (r[1] - p[1]) * (q[0] - p[0])) / d
            return 0.001 < t < 0.999 and 0.001 < u < 0.999

        found = set()
        for i in range(len(segs)):
            for j in range(i + 1, len(segs)):
                ei, si = segs[i]
                ej, sj = segs[j]
                if {ei["from"], ei["to"]} & {ej["from"], ej["to"]}:
                    continue
                if {ei["from"], ei["to"]} == {ej["from"], ej["to"]}:
                    continue
                if any(inter(a[0], a[1], b[0], b[1]) for a in si for b in sj):
                    found.add((ei["id"], ej["id"]))
        bad = [(a, b) for a, b in sorted(found) if not self.crossing_ok(a, b)]
        return sorted(found), bad

    def crossing_ok(self, a, b):
        for pa, pb in self.expected_crossings:
            if (a.startswith(pa) and b.startswith(pb)) or (a.startswith(pb) and b.startswith(pa)):
                return True
        return False

    def write(self, base):
        d = os.path.join(base, self.name)
        os.makedirs(d, exist_ok=True)
        head = '<?xml version="1.0" encoding="UTF-8"?>\n<!-- Generated by sumo-nets/gen_towns.py: edit the script, not this file. -->\n'
        doc = "<!--\n" + "\n".join("    " + line if line else "" for line in self.doc.strip("\n").split("\n")) + "\n-->\n"
        with open(os.path.join(d, self.name + ".nod.xml"), "w", newline="\n") as f:
            f.write(head + doc)
            f.write('<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
                    'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">\n')
            for nid in sorted(self.nodes):
                x, y, typ = self.nodes[nid]
                f.write('    <node id="%s" x="%s" y="%s" type="%s"/>\n' % (nid, fmt(x), fmt(y), typ))
            f.write("</nodes>\n")
        with open(os.path.join(d, self.name + ".edg.xml"), "w", newline="\n") as f:
            f.write(head + doc)
            f.write('<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
                    'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">\n')
            for e in sorted(self.edges, key=lambda e: e["id"]):
                attrs = ['id="%s"' % e["id"], 'from="%s"' % e["from"], 'to="%s"' % e["to"], 'type="%s"' % e["type"]]
                for k in sorted(e):
                    if k in ("id", "from", "to", "type", "shape"):
                        continue
                    attrs.append('%s="%s"' % (k, e[k]))
                if "shape" in e:
                    attrs.append('shape="%s"' % " ".join(pt(p) for p in e["shape"]))
                f.write("    <edge %s/>\n" % " ".join(attrs))
            for r in self.roundabouts:
                f.write('    <roundabout nodes="%s" edges="%s"/>\n' % (" ".join(r[0]), " ".join(r[1])))
            f.write("</edges>\n")
        with open(os.path.join(d, self.name + ".netccfg"), "w", newline="\n") as f:
            f.write(netccfg(self))


COMMON_OPTIONS = [
    ("input", "type-files", "../types.typ.xml", "lane numbers, speeds, widths, sidewalks per road type"),
    ("processing", "offset.disable-normalization", "true",
     "keep the source coordinates: routes and scenarios can be written against the sources"),
    ("processing", "no-turnarounds.except-deadend", "true",
     "no U-turns at junctions (there are no dead ends in these towns)"),
    ("pedestrian", "crossings.guess", "true",
     "zebra crossings wherever sidewalks meet at a junction (signalised at traffic lights)"),
    ("pedestrian", "walkingareas", "true",
     "walking areas join sidewalks and crossings, so pedestrians never jump across a junction"),
    ("tls_building", "tls.default-type", "static", "fixed-time programs (90 s cycle), reproducible"),
    ("junctions", "junctions.corner-detail", "5", "rounded kerbs"),
]


def netccfg(town):
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- Generated by sumo-nets/gen_towns.py: edit the script, not this file. -->",
             "<!--",
             "    netconvert configuration of %s: every option of its build is here." % town.name,
             "    Canonical build: `tat-sumo net build` (src/net/build.rs, build_town), which runs",
             "    `netconvert -c %s.netccfg -o <out>` and replaces netconvert's header comment" % town.name,
             "    (date, options) by a fixed one so the built file is reproducible byte for byte.",
             "-->",
             '<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">']
    opts = [("input", "node-files", town.name + ".nod.xml", ""),
            ("input", "edge-files", town.name + ".edg.xml", "")] + COMMON_OPTIONS[:1] + [
        ("output", "output-file", "../%s.net.xml" % town.name, "overridden by the build with -o")] + COMMON_OPTIONS[1:] + town.options
    sections = []
    for sec, _, _, _ in opts:
        if sec not in sections:
            sections.append(sec)
    for sec in sections:
        lines.append("    <%s>" % sec)
        for s, k, v, c in opts:
            if s != sec:
                continue
            if c:
                lines.append("        <!-- %s -->" % c)
            lines.append('        <%s value="%s"/>' % (k, v))
        lines.append("    </%s>" % sec)
    lines.append("</configuration>")
    return "\n".join(lines) + "\n"


def grid_nodes(town, xs, ys, typ_fn):
    """Nodes <letter><digit> (column letter A.., row digit 0..) at the given coordinates."""
    for i, x in enumerate(xs):
        for j, y in enumerate(ys):
            t = typ_fn(i, j)
            if t is not None:
                town.node("%s%d" % (chr(65 + i), j), x, y, t)


def g(i, j):
    return "%s%d" % (chr(65 + i), j)


# ----------------------------------------------------------------------------------------
# town01: small town, one lane each way, only T-junctions (like CARLA Town01)
# ----------------------------------------------------------------------------------------
def town01():
    t = Town("town01", """
town01: a small town of 400 m x 300 m, one lane each way (3.2 m, 50 km/h), sidewalks.
Every junction is a T: three north-south streets (x = 100, 200, 300) run from the
southern to the northern border road, and short east-west streets join them in a
staggered pattern (never two facing each other), so no junction has four arms.
The nine T-junctions on the inner streets have traffic lights, the border ones priority.
""")
    xs = [0, 100, 200, 300, 400]
    ys = [0, 100, 150, 200, 300]
    # which (column, row) nodes exist
    exist = {(0, 0), (0, 1), (0, 3), (0, 4), (4, 0), (4, 2), (4, 4)}
    for i in (1, 2, 3):
        for j in range(5):
            exist.add((i, j))
    for (i, j) in sorted(exist):
        inner = i in (1, 2, 3) and j in (1, 2, 3)
        t.node(g(i, j), xs[i], ys[j], "traffic_light" if inner else "priority")
    # border
    for a, b in [((0, 0), (1, 0)), ((1, 0), (2, 0)), ((2, 0), (3, 0)), ((3, 0), (4, 0)),
                 ((0, 4), (1, 4)), ((1, 4), (2, 4)), ((2, 4), (3, 4)), ((3, 4), (4, 4)),
                 ((0, 0), (0, 1)), ((0, 1), (0, 3)), ((0, 3), (0, 4)),
                 ((4, 0), (4, 2)), ((4, 2), (4, 4))]:
        t.road(g(*a), g(*b), "local")
    # north-south streets
    for i in (1, 2, 3):
        for j in range(4):
            t.road(g(i, j), g(i, j + 1), "local")
    # staggered east-west streets
    for a, b in [((0, 1), (1, 1)), ((0, 3), (1, 3)), ((1, 2), (2, 2)), ((2, 1), (3, 1)),
                 ((2, 3), (3, 3)), ((3, 2), (4, 2))]:
        t.road(g(*a), g(*b), "local")
    return t


# ----------------------------------------------------------------------------------------
# town02: smaller than town01, T-junctions
# ----------------------------------------------------------------------------------------
def town02():
    t = Town("town02", """
town02: a smaller town of 200 m x 180 m, one lane each way (3.2 m, 50 km/h), sidewalks.
A rectangle of border roads with one north-south street (x = 100) and two short
east-west streets leaving it to opposite sides, so all six junctions are T-junctions;
the two on the inner street have traffic lights.
""")
    t.node("A0", 0, 0)
    t.node("B0", 100, 0)
    t.node("C0", 200, 0)
    t.node("A1", 0, 70)
    t.node("B1", 100, 70, "traffic_light")
    t.node("B2", 100, 120, "traffic_light")
    t.node("C2", 200, 120)
    t.node("A3", 0, 180)
    t.node("B3", 100, 180)
    t.node("C3", 200, 180)
    for a, b in [("A0", "B0"), ("B0", "C0"), ("C0", "C2"), ("C2", "C3"), ("A3", "B3"), ("B3", "C3"),
                 ("A0", "A1"), ("A1", "A3"), ("B0", "B1"), ("B1", "B2"), ("B2", "B3"),
                 ("A1", "B1"), ("B2", "C2")]:
        t.road(a, b, "local")
    return t


# ----------------------------------------------------------------------------------------
# town03: larger urban, multi-lane avenues, a roundabout and a five-way junction
# ----------------------------------------------------------------------------------------
def town03():
    t = Town("town03", """
town03: a larger city of 600 m x 450 m on a 150 m grid (columns A-E, rows 0-3).
- Avenues with two lanes each way: row 1 (y = 150) and column C (x = 300); other
  streets one lane each way; all 50 km/h with sidewalks.
- A one-lane roundabout (radius 25 m, nodes RE RN RW RS, counter-clockwise) replaces
  the junction at (450, 300).
- A diagonal street B1-C2 makes B1 and C2 five-way junctions (traffic lights).
- Traffic lights on the avenues and at B2; priority junctions elsewhere.
""")
    xs = [0, 150, 300, 450, 600]
    ys = [0, 150, 300, 450]
    tls = {"A1", "B1", "C1", "D1", "E1", "C0", "C3", "C2", "B2"}
    for i, x in enumerate(xs):
        for j, y in enumerate(ys):
            if (i, j) == (3, 2):
                continue
            t.node(g(i, j), x, y, "traffic_light" if g(i, j) in tls else "priority")
    cx, cy, r = 450, 300, 25
    rb = {"RE": 0, "RN": 90, "RW": 180, "RS": 270}
    for nid, a in rb.items():
        t.node(nid, cx + r * math.cos(math.radians(a)), cy + r * math.sin(math.radians(a)))

    def street(a, b):
        avenue = (a[1] == "1" and b[1] == "1") or (a[0] == "C" and b[0] == "C")
        t.road(a, b, "avenue2" if avenue else "local")

    for j in range(4):
        for i in range(4):
            a, b = g(i, j), g(i + 1, j)
            if j == 2 and i == 2:
                street(a, "RW")
            elif j == 2 and i == 3:
                street("RE", b)
            else:
                street(a, b)
    for i in range(5):
        for j in range(3):
            a, b = g(i, j), g(i, j + 1)
            if i == 3 and j == 1:
                street(a, "RS")
            elif i == 3 and j == 2:
                street("RN", b)
            else:
                street(a, b)
    t.road("B1", "C2", "local")  # the diagonal: five-way junctions at both ends
    order = ["RE", "RN", "RW", "RS"]
    ring_edges = []
    for k in range(4):
        a, b = order[k], order[(k + 1) % 4]
        a0 = rb[a]
        arc = [(cx + r * math.cos(math.radians(a0 + d)), cy + r * math.sin(math.radians(a0 + d)))
               for d in range(0, 91, 15)]
        ring_edges.append(t.edge(a, b, "local", arc, spreadType="center"))
    t.roundabouts.append((order, ring_edges))
    return t


# ----------------------------------------------------------------------------------------
# town04: a town inside a motorway loop, joined by two interchanges
# ----------------------------------------------------------------------------------------
def town04():
    t = Town("town04", """
town04: a small town (4 x 3 junctions, 200 m blocks, centre row y = 500 an avenue)
inside a motorway loop of 1400 m x 1000 m: two carriageways of two lanes (100 km/h),
the outer (O*) driving counter-clockwise, the inner (I*) clockwise, 10 m apart.
Interchanges west (TW) and east (TE): a link road from the town (two lanes each way,
60 km/h) ends at a signalised ramp terminal with an off-ramp and an on-ramp (one lane,
80 km/h) to each carriageway. Ramps of the far (outer) carriageway pass over the inner
one: their centre lines cross it without a junction (a bridge; there is no z here).
""", expected_crossings=[("OW_DTW", "I"), ("TWOW_M", "I"), ("OE_DTE", "I"), ("TEOE_M", "I")])
    xs = [400, 600, 800, 1000]
    ys = [300, 500, 700]
    for i, x in enumerate(xs):
        for j, y in enumerate(ys):
            t.node(g(i, j), x, y, "traffic_light" if j == 1 else "priority")
    for j in range(3):
        for i in range(3):
            t.road(g(i, j), g(i + 1, j), "avenue2" if j == 1 else "local")
    for i in range(4):
        for j in range(2):
            t.road(g(i, j), g(i, j + 1), "local")
    # motorway rings
    outer = rounded_rect(0, 0, 1400, 1000, 150)                     # counter-clockwise
    inner = list(reversed(rounded_rect(10, 10, 1390, 990, 140)))    # clockwise
    t.node("TW", 150, 500, "traffic_light")
    t.node("TE", 1250, 500, "traffic_light")
    # west side: outer heads south, inner north; east side mirrored through (700, 500)
    def mirror(p):
        return (1400 - p[0], 1000 - p[1])
    west = {"OW_D": (0, 750), "OW_M": (0, 250), "IW_D": (10, 350), "IW_M": (10, 650)}
    for nid, p in west.items():
        t.node(nid, *p)
        t.node(nid.replace("W_", "E_"), *mirror(p))
    t.road("A1", "TW", "connector")
    t.road("D1", "TE", "connector")
    ramps = {  # (from, to, control point of the curve)
        ("IW_D", "TW"): (10, 480), ("TW", "IW_M"): (10, 520),
        ("OW_D", "TW"): (0, 620), ("TW", "OW_M"): (0, 380),
    }
    for (a, b), c in ramps.items():
        t.oneway(a, b, "ramp", bezier(t.pos(a), c, t.pos(b)))
        a2, b2 = a.replace("W", "E"), b.replace("W", "E")
        t.oneway(a2, b2, "ramp", bezier(t.pos(a2), mirror(c), t.pos(b2)))
    for a, b, eid in [("OW_D", "OW_M", "OW"), ("OW_M", "OE_D", "OS"), ("OE_D", "OE_M", "OE"), ("OE_M", "OW_D", "ON")]:
        t.oneway(a, b, "motorway2", ring_path(outer, t.pos(a), t.pos(b)), eid=eid)
    for a, b, eid in [("IW_D", "IW_M", "IW"), ("IW_M", "IE_D", "IN"), ("IE_D", "IE_M", "IE"), ("IE_M", "IW_D", "IS")]:
        t.oneway(a, b, "motorway2", ring_path(inner, t.pos(a), t.pos(b)), eid=eid)
    return t


# ----------------------------------------------------------------------------------------
# town05: grid of signalised cross junctions, two lanes each way, multi-lane ring
# ----------------------------------------------------------------------------------------
def town05():
    t = Town("town05", """
town05 (held-out evaluation town): a 6 x 6 grid of junctions (columns A-F, rows 0-5)
with 110 m blocks from (150, 150) to (700, 700); every street has two lanes each way
(3.2 m, 50 km/h) and sidewalks; all grid junctions except the four corners are
signalised. Around it a ring road of 850 m x 850 m (rounded corners, radius 80 m)
with three lanes each way at 60 km/h, joined to the grid by eight two-lane links
(from columns/rows B and E), each meeting the ring at a signalised T (R*).
""")
    xs = [150 + 110 * i for i in range(6)]
    for i, x in enumerate(xs):
        for j, y in enumerate(xs):
            corner = i in (0, 5) and j in (0, 5)
            t.node(g(i, j), x, y, "priority" if corner else "traffic_light")
    for j in range(6):
        for i in range(5):
            t.road(g(i, j), g(i + 1, j), "avenue2")
    for i in range(6):
        for j in range(5):
            t.road(g(i, j), g(i, j + 1), "avenue2")
    ring = rounded_rect(0, 0, 850, 850, 80)  # counter-clockwise
    # ring junctions, in counter-clockwise order starting at the south side
    rnodes = [("RS1", (xs[1], 0), g(1, 0)), ("RS4", (xs[4], 0), g(4, 0)),
              ("RE1", (850, xs[1]), g(5, 1)), ("RE4", (850, xs[4]), g(5, 4)),
              ("RN4", (xs[4], 850), g(4, 5)), ("RN1", (xs[1], 850), g(1, 5)),
              ("RW4", (0, xs[4]), g(0, 4)), ("RW1", (0, xs[1]), g(0, 1))]
    for nid, p, link in rnodes:
        t.node(nid, *p, "traffic_light")
        t.road(link, nid, "avenue2")
    for k in range(len(rnodes)):
        a, pa, _ = rnodes[k]
        b, pb, _ = rnodes[(k + 1) % len(rnodes)]
        t.road(a, b, "ring3", ring_path(ring, pa, pb))
    return t


# ----------------------------------------------------------------------------------------
# town06: long motorway with entries and exits
# ----------------------------------------------------------------------------------------
def town06():
    t = Town("town06", """
town06: a 2.6 km motorway, three lanes each way (120 km/h), carriageways 14 m apart
(eastbound EB at y = 0, westbound WB at y = 14), closed at both ends by two-lane turning
loops (60 km/h) so traffic can run for ever. Three interchanges at x = 500, 1300, 2100:
from each, a signalised ramp terminal T<x> has an exit and an entry to both carriageways
(one lane, 80 km/h; the eastbound ramps pass over the westbound carriageway without a
junction), and a link road north to a ladder of local streets (y = 200 and 330, 50 km/h,
sidewalks, signalised where the links arrive).
""", expected_crossings=[("EBX", "WB"), ("T", "WB")])
    X = [500, 1300, 2100]
    L = 2600
    # carriageway nodes: ends and ramp junctions
    eb = [("EB0", 0)]
    wb = [("WB0", 0)]
    for x in X:
        eb += [("EBX%d" % x, x - 320), ("EBN%d" % x, x + 320)]  # eXit, eNtry
        wb += [("WBN%d" % x, x - 180), ("WBX%d" % x, x + 180)]
    eb.append(("EB%d" % L, L))
    wb.append(("WB%d" % L, L))
    for nid, x in eb:
        t.node(nid, x, 0)
    for nid, x in wb:
        t.node(nid, x, 14)
    eb.sort(key=lambda n: n[1])
    wb.sort(key=lambda n: -n[1])
    for (a, _), (b, _) in zip(eb, eb[1:]):
        t.oneway(a, b, "motorway3")
    for (a, _), (b, _) in zip(wb, wb[1:]):
        t.oneway(a, b, "motorway3")
    # turning loops (balloon shaped, ~100 m wide)
    t.oneway("EB%d" % L, "WB%d" % L, "turnloop",
             cubic((L, 0), (L + 150, -106), (L + 150, 120), (L, 14)))
    t.oneway("WB0", "EB0", "turnloop", cubic((0, 14), (-150, 120), (-150, -106), (0, 0)))
    # interchanges
    ys = [200, 330]
    lx = [100, 500, 900, 1300, 1700, 2100, 2500]
    for i, x in enumerate(lx):
        for j, y in enumerate(ys):
            t.node(g(i, j), x, y, "traffic_light" if (j == 0 and x in X) else "priority")
    for j in range(2):
        for i in range(len(lx) - 1):
            t.road(g(i, j), g(i + 1, j), "local")
    for i in range(len(lx)):
        t.road(g(i, 0), g(i, 1), "local")
    for x in X:
        tn = "T%d" % x
        t.node(tn, x, 110, "traffic_light")
        t.road(tn, g(lx.index(x), 0), "connector")
        t.oneway("WBX%d" % x, tn, "ramp", bezier((x + 180, 14), (x + 40, 14), (x, 110)))
        t.oneway(tn, "WBN%d" % x, "ramp", bezier((x, 110), (x - 40, 14), (x - 180, 14)))
        t.oneway("EBX%d" % x, tn, "ramp", bezier((x - 320, 0), (x - 60, 0), (x, 110)))
        t.oneway(tn, "EBN%d" % x, "ramp", bezier((x, 110), (x + 60, 0), (x + 320, 0)))
    return t


def cubic(p0, p1, p2, p3, n=24):
    out = []
    for i in range(n + 1):
        s = i / n
        a, b, c, d = (1 - s) ** 3, 3 * s * (1 - s) ** 2, 3 * s * s * (1 - s), s ** 3
        out.append((a * p0[0] + b * p1[0] + c * p2[0] + d * p3[0], a * p0[1] + b * p1[1] + c * p2[1] + d * p3[1]))
    return out


# ----------------------------------------------------------------------------------------
# town07: rural, narrow roads, stop-controlled junctions, no traffic lights
# ----------------------------------------------------------------------------------------
def town07():
    t = Town("town07", """
town07: countryside of about 1000 m x 900 m around a village. Narrow lanes (3.0 m), no
traffic lights. The village (A0-C1, 100 m blocks, 50 km/h, narrow sidewalks) has
all-way stops; the rural loop road F1-F3-F5-F2-F4-F6 (80 km/h) and the radial lanes
from the village to it (60 km/h) meet at junctions where the radial lane must stop
(priority_stop). Rural roads curve gently and have no sidewalks.
""")
    for i, x in enumerate([400, 500, 600]):
        for j, y in enumerate([400, 500]):
            t.node(g(i, j), x, y, "allway_stop")
    farms = {"F1": (100, 120), "F2": (150, 780), "F3": (980, 820), "F4": (920, 130),
             "F5": (560, 880), "F6": (480, 40)}
    for nid, p in farms.items():
        t.node(nid, *p, "priority_stop")
    for j in range(2):
        for i in range(2):
            t.road(g(i, j), g(i + 1, j), "village")
    for i in range(3):
        t.road(g(i, 0), g(i, 1), "village")
    # loop road (major) with gentle curves
    for a, b, amp in [("F1", "F6", 25), ("F6", "F4", -30), ("F4", "F3", 40), ("F3", "F5", -20),
                      ("F5", "F2", 30), ("F2", "F1", -35)]:
        t.road(a, b, "rural", wiggle(t.pos(a), t.pos(b), amp))
    # radial lanes (minor, stop at the loop road)
    for a, b, amp in [("A0", "F1", 20), ("A1", "F2", -15), ("C1", "F3", 25), ("C0", "F4", -20),
                      ("B1", "F5", 10), ("B0", "F6", -10)]:
        t.road(a, b, "rural_minor", wiggle(t.pos(a), t.pos(b), amp))
    return t


# ----------------------------------------------------------------------------------------
# town10: dense downtown
# ----------------------------------------------------------------------------------------
def town10():
    t = Town("town10", """
town10: downtown of 400 m x 300 m with short blocks (80 m x 75 m; columns A-F, rows 0-4),
wide sidewalks (3 m) and traffic lights at every junction with three or more arms.
Row 2 (y = 150) is a boulevard with three lanes each way, rows 1 and 3 and column C
(x = 160) are avenues with two lanes each way, the rest one lane each way; 50 km/h.
""")
    xs = [80 * i for i in range(6)]
    ys = [75 * j for j in range(5)]
    for i, x in enumerate(xs):
        for j, y in enumerate(ys):
            corner = i in (0, 5) and j in (0, 4)
            t.node(g(i, j), x, y, "priority" if corner else "traffic_light")
    for j in range(5):
        typ = {1: "downtown_av2", 2: "downtown_av3", 3: "downtown_av2"}.get(j, "downtown")
        for i in range(5):
            t.road(g(i, j), g(i + 1, j), typ)
    for i in range(6):
        typ = "downtown_av2" if i == 2 else "downtown"
        for j in range(4):
            t.road(g(i, j), g(i, j + 1), typ)
    return t


TOWNS = [town01, town02, town03, town04, town05, town06, town07, town10]


def main(argv):
    base = HERE
    if argv[:1] == ["--out"] and len(argv) == 2:
        base = argv[1]
    elif argv:
        print(__doc__, file=sys.stderr)
        return 2
    ok = True
    for make in TOWNS:
        t = make()
        crossings, bad = t.check_crossings()
        if bad:
            ok = False
            print("%s: unexpected geometric crossings: %s" % (t.name, bad), file=sys.stderr)
        t.write(base)
        print("%s: %d nodes, %d edges, %d grade-separated crossings" % (t.name, len(t.nodes), len(t.edges), len(crossings)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
