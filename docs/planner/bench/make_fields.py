#!/usr/bin/env python3
"""Writes the generated planar fields of bench/NOTES.md's checks since 2026-12-16 (x,y metres, CSV).

usage: make_fields.py OUTDIR

u200/u500/u1000: uniform in a 3 km square; c1000: 12 Gaussian clusters (sigma 60 m) with
centres uniform in a 5 km square; g400: 20 x 20 grid at 10 m with 0.5 m jitter; corr500:
uniform in a 5 km x 50 m strip; ring600: a 1 km circle with 5 m jitter. One seeded stream
(random.Random(11)) in this order, so the files are the same on every machine.

Also clustered_400_1 and clustered_400_6 (10 Gaussian clusters, sigma 60 m, centres uniform in
a 5 km square, each from its own random.Random(seed)): the two fields of data/fields/ that the
planner tests use; c700 (20 clusters, sigma 100 m, centres uniform in a 10 km square,
random.Random(5)); c1500_40 (40 clusters, sigma 30 m, 8 km square, random.Random(31)) and
c1200_5 (5 wide clusters, sigma 200 m, 6 km square, random.Random(32)).

The ninth session's fields (ninth_session_fields): uniform u150/u250/u400/v300/v450/v600,
clustered c200/c300/k350/k800, grids g225 and h500, corridors corr250 (3 km x 40 m) and w400
(4 km x 60 m), ring300. The tenth session's (tenth_session_fields): corr10k (10 000 sites in a
50 km x 200 m strip), g10k (100 x 100 grid at 100 m, 1 m jitter), c5k (40 clusters of 125,
sigma 300 m, centres in a 20 km square). The twelfth session's (twelfth_session_fields), for the
long-edge kick at neighbouring links: c3k_100 (3000 sites, 100 clusters, sigma 30 m, 15 km
square), c1200_60, c500_50, c2000_30, c800_20m (20 clusters of sigma 10-100 m) and gc1000 (a
5 x 5 grid of clusters 1 km apart, 40 sites each, sigma 15 m); and from one more stream
lines1000, gridexact400, ringcl600, mixed1000, survey1500 (15 slanted survey lines, one site in
ten left out) and dense_sparse800, the shapes of its last check. The thirteenth session's
(thirteenth_session_fields): sampling grids whose lines lie farther apart than their stations,
with an odd number of lines: ag1000 (25 lines of 40 stations, 25 m x 100 m, exact), agj1000 (the
same with 3 m jitter), ag1500s (15 slanted lines of 100, 25 m x 120 m, one station in twenty left
out), ag15x30 (15 lines of 30, 20 m x 60 m) and ag25x20 (25 lines of 20, 25 m x 100 m). The
twentieth session's (twentieth_session_fields): nu2000, nu3000, nu5000 and nul1500 (lat,lon)
uniform; grids ng33 (33 x 33 at 10 m), ng45x22 (jittered), nghole (40 x 40, 30 % left out) and
ngll31 (lat,lon); nrings (three concentric rings), nring1500; corridors ncorrL (an L) and
ncorr1000; clusters nc1500 and nc600ll (lat,lon); and uniform ub1500, ub2000, uc2000, ub2500,
each from its own random.Random(71..74), for open routes; for the race's limit corr3k (15 km x
80 m) and g54 (54 x 55 at 20 m, jittered), corr5k (25 km x 100 m) and g70 (70 x 70), u10k.
"""
import math
import os
import random
import sys


def write(outdir, name, pts):
    with open(os.path.join(outdir, name + ".csv"), "w") as f:
        f.write("x,y\n")
        for x, y in pts:
            f.write(f"{x:.3f},{y:.3f}\n")


def main():
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):  # an option is not a folder to write into
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    r = random.Random(11)
    for n in (200, 500, 1000):
        write(out, f"u{n}", [(r.uniform(0, 3000), r.uniform(0, 3000)) for _ in range(n)])
    centres = [(r.uniform(0, 5000), r.uniform(0, 5000)) for _ in range(12)]
    write(out, "c1000", [(c[0] + r.gauss(0, 60), c[1] + r.gauss(0, 60)) for c in (r.choice(centres) for _ in range(1000))])
    write(out, "g400", [(10 * i + r.uniform(-0.5, 0.5), 10 * j + r.uniform(-0.5, 0.5)) for i in range(20) for j in range(20)])
    write(out, "corr500", [(r.uniform(0, 5000), r.uniform(0, 50)) for _ in range(500)])
    write(out, "ring600", [(1000 * math.cos(t) + r.uniform(-5, 5), 1000 * math.sin(t) + r.uniform(-5, 5))
                           for t in (r.uniform(0, 2 * math.pi) for _ in range(600))])
    for seed in (1, 6):
        r = random.Random(seed)
        centres = [(r.uniform(0, 5000), r.uniform(0, 5000)) for _ in range(10)]
        write(out, f"clustered_400_{seed}",
              [(c[0] + r.gauss(0, 60), c[1] + r.gauss(0, 60)) for c in (r.choice(centres) for _ in range(400))])
    r = random.Random(5)
    centres = [(r.uniform(0, 10000), r.uniform(0, 10000)) for _ in range(20)]
    write(out, "c700", [(c[0] + r.gauss(0, 100), c[1] + r.gauss(0, 100)) for c in (r.choice(centres) for _ in range(700))])
    for name, n, k, sigma, side, seed in (("c1500_40", 1500, 40, 30, 8000, 31), ("c1200_5", 1200, 5, 200, 6000, 32)):
        r = random.Random(seed)
        centres = [(r.uniform(0, side), r.uniform(0, side)) for _ in range(k)]
        write(out, name, [(c[0] + r.gauss(0, sigma), c[1] + r.gauss(0, sigma)) for c in (r.choice(centres) for _ in range(n))])
    ninth_session_fields(out)
    tenth_session_fields(out)
    twelfth_session_fields(out)
    thirteenth_session_fields(out)
    fifteenth_session_fields(out)
    twentieth_session_fields(out)


def ninth_session_fields(out):
    """The fields of the ninth session's kick-budget and gap-tolerance checks (two seeded streams)."""
    r = random.Random(77)
    write(out, "u250", [(r.uniform(0, 3000), r.uniform(0, 3000)) for _ in range(250)])
    write(out, "u150", [(r.uniform(0, 2000), r.uniform(0, 2000)) for _ in range(150)])
    centres = [(r.uniform(0, 4000), r.uniform(0, 4000)) for _ in range(8)]
    write(out, "c200", [(c[0] + r.gauss(0, 80), c[1] + r.gauss(0, 80)) for c in (r.choice(centres) for _ in range(200))])
    write(out, "g225", [(10 * i + r.uniform(-0.5, 0.5), 10 * j + r.uniform(-0.5, 0.5)) for i in range(15) for j in range(15)])
    write(out, "ring300", [(1000 * math.cos(t) + r.uniform(-5, 5), 1000 * math.sin(t) + r.uniform(-5, 5))
                           for t in (r.uniform(0, 2 * math.pi) for _ in range(300))])
    write(out, "corr250", [(r.uniform(0, 3000), r.uniform(0, 40)) for _ in range(250)])
    centres = [(r.uniform(0, 6000), r.uniform(0, 6000)) for _ in range(25)]
    write(out, "c300", [(c[0] + r.gauss(0, 40), c[1] + r.gauss(0, 40)) for c in (r.choice(centres) for _ in range(300))])
    write(out, "u400", [(r.uniform(0, 3000), r.uniform(0, 3000)) for _ in range(400)])
    r = random.Random(2027)
    write(out, "v300", [(r.uniform(0, 3000), r.uniform(0, 3000)) for _ in range(300)])
    write(out, "v450", [(r.uniform(0, 4000), r.uniform(0, 4000)) for _ in range(450)])
    write(out, "v600", [(r.uniform(0, 5000), r.uniform(0, 5000)) for _ in range(600)])
    centres = [(r.uniform(0, 5000), r.uniform(0, 5000)) for _ in range(15)]
    write(out, "k350", [(c[0] + r.gauss(0, 70), c[1] + r.gauss(0, 70)) for c in (r.choice(centres) for _ in range(350))])
    write(out, "h500", [(10 * i + r.uniform(-1, 1), 10 * j + r.uniform(-1, 1)) for i in range(20) for j in range(25)])
    write(out, "w400", [(r.uniform(0, 4000), r.uniform(0, 60)) for _ in range(400)])
    centres = [(r.uniform(0, 8000), r.uniform(0, 8000)) for _ in range(6)]
    write(out, "k800", [(c[0] + r.gauss(0, 250), c[1] + r.gauss(0, 250)) for c in (r.choice(centres) for _ in range(800))])


def tenth_session_fields(out):
    """The large fields of the tenth session's checks: a corridor, a grid, clusters."""
    r = random.Random(99)
    write(out, "corr10k", [(r.uniform(0, 50000), r.uniform(0, 200)) for _ in range(10000)])
    r = random.Random(98)
    pts = [(100.0 * i + r.uniform(-1, 1), 100.0 * j + r.uniform(-1, 1)) for i in range(100) for j in range(100)]
    r.shuffle(pts)
    write(out, "g10k", pts)
    r = random.Random(4242)
    centres = [(r.uniform(0, 20000), r.uniform(0, 20000)) for _ in range(40)]
    pts = [(c[0] + r.gauss(0, 300), c[1] + r.gauss(0, 300)) for c in centres for _ in range(125)]
    r.shuffle(pts)
    write(out, "c5k", pts)


def twelfth_session_fields(out):
    """Fields with many clusters: more links between clusters than the long-edge kick's pool of 12."""
    r = random.Random(123)
    centres = [(r.uniform(0, 15000), r.uniform(0, 15000)) for _ in range(100)]
    write(out, "c3k_100", [(c[0] + r.gauss(0, 30), c[1] + r.gauss(0, 30)) for c in (r.choice(centres) for _ in range(3000))])
    centres = [(r.uniform(0, 10000), r.uniform(0, 10000)) for _ in range(60)]
    write(out, "c1200_60", [(c[0] + r.gauss(0, 40), c[1] + r.gauss(0, 40)) for c in (r.choice(centres) for _ in range(1200))])
    r = random.Random(7)
    centres = [(r.uniform(0, 5000), r.uniform(0, 5000)) for _ in range(50)]
    write(out, "c500_50", [(c[0] + r.gauss(0, 20), c[1] + r.gauss(0, 20)) for c in (r.choice(centres) for _ in range(500))])
    centres = [(r.uniform(0, 10000), r.uniform(0, 10000)) for _ in range(30)]
    write(out, "c2000_30", [(c[0] + r.gauss(0, 80), c[1] + r.gauss(0, 80)) for c in (r.choice(centres) for _ in range(2000))])
    centres = [(r.uniform(0, 8000), r.uniform(0, 8000), r.uniform(10, 100)) for _ in range(20)]
    write(out, "c800_20m", [(c[0] + r.gauss(0, c[2]), c[1] + r.gauss(0, c[2])) for c in (r.choice(centres) for _ in range(800))])
    write(out, "gc1000", [(1000 * i + r.gauss(0, 15), 1000 * j + r.gauss(0, 15))
                          for i in range(5) for j in range(5) for _ in range(40)])
    r = random.Random(2026)
    write(out, "lines1000", [(25 * i + r.uniform(-1, 1), 200 * j + r.uniform(-1, 1)) for j in range(20) for i in range(50)])
    write(out, "gridexact400", [(50.0 * i, 50.0 * j) for i in range(20) for j in range(20)])
    centres = [(3000 * math.cos(2 * math.pi * k / 12), 3000 * math.sin(2 * math.pi * k / 12)) for k in range(12)]
    write(out, "ringcl600", [(c[0] + r.gauss(0, 40), c[1] + r.gauss(0, 40)) for c in (r.choice(centres) for _ in range(600))])
    centres = [(r.uniform(0, 6000), r.uniform(0, 6000)) for _ in range(5)]
    write(out, "mixed1000", [(r.uniform(0, 6000), r.uniform(0, 6000)) for _ in range(500)] +
          [(c[0] + r.gauss(0, 50), c[1] + r.gauss(0, 50)) for c in (r.choice(centres) for _ in range(500))])
    write(out, "survey1500", [(i * 30 + r.gauss(0, 3), j * 150 + 0.2 * i * 30 + r.gauss(0, 3))
                              for j in range(15) for i in range(100) if r.random() < 0.9][:1500])
    write(out, "dense_sparse800", [(r.gauss(0, 100), r.gauss(0, 100)) for _ in range(600)] +
          [(r.uniform(-8000, 8000), r.uniform(-8000, 8000)) for _ in range(200)])


def thirteenth_session_fields(out):
    """Sampling grids with an odd number of lines, set farther apart than their stations."""
    write(out, "ag1000", [(25.0 * i, 100.0 * j) for j in range(25) for i in range(40)])
    r = random.Random(17)
    write(out, "agj1000", [(25.0 * i + r.uniform(-3, 3), 100.0 * j + r.uniform(-3, 3)) for j in range(25) for i in range(40)])
    write(out, "ag1500s", [(25.0 * i + r.uniform(-2, 2), 120.0 * j + 0.15 * i * 25 + r.uniform(-2, 2))
                           for j in range(15) for i in range(100) if r.random() > 0.05])
    write(out, "ag15x30", [(20.0 * i, 60.0 * j) for j in range(15) for i in range(30)])
    write(out, "ag25x20", [(25.0 * i, 100.0 * j) for j in range(25) for i in range(20)])


def fifteenth_session_fields(out):
    """Sampling grids turned off the axes, as lines come out of geographic input, and a survey
    grid of 10 000 sites."""
    def turned(pts, degrees):
        t = math.radians(degrees)
        return [(x * math.cos(t) - y * math.sin(t), x * math.sin(t) + y * math.cos(t)) for x, y in pts]
    write(out, "rot15x30", turned([(20.0 * i, 60.0 * j) for j in range(15) for i in range(30)], 30))
    write(out, "rot1000", turned([(25.0 * i, 100.0 * j) for j in range(25) for i in range(40)], 17))
    write(out, "ag10k", [(25.0 * i, 100.0 * j) for j in range(51) for i in range(196)])


def write_latlon(outdir, name, pts):
    """x,y metres written as lat,lon about a point near the Ity mine (local equirectangular)."""
    with open(os.path.join(outdir, name + ".csv"), "w") as f:
        f.write("lat,lon\n")
        for x, y in pts:
            lat = 6.87 + y / 111320.0
            lon = -8.10 + x / (111320.0 * math.cos(math.radians(6.87)))
            f.write(f"{lat:.7f},{lon:.7f}\n")


def twentieth_session_fields(out):
    """Shapes not measured before: uniform 2000-5000, grids odd and with holes, concentric rings,
    an L-shaped corridor, clusters, and lat/lon input (the "n" prefix keeps them apart)."""
    r = random.Random(20261221)
    write(out, "nu2000", [(r.uniform(0, 4000), r.uniform(0, 4000)) for _ in range(2000)])
    write(out, "nu3000", [(r.uniform(0, 5000), r.uniform(0, 5000)) for _ in range(3000)])
    write(out, "nu5000", [(r.uniform(0, 7000), r.uniform(0, 7000)) for _ in range(5000)])
    write_latlon(out, "nul1500", [(r.uniform(0, 3000), r.uniform(0, 3000)) for _ in range(1500)])
    write(out, "ng33", [(10.0 * i, 10.0 * j) for i in range(33) for j in range(33)])
    write(out, "ng45x22", [(20.0 * i + r.uniform(-1, 1), 20.0 * j + r.uniform(-1, 1)) for i in range(45) for j in range(22)])
    write(out, "nghole", [(15.0 * i, 15.0 * j) for i in range(40) for j in range(40) if r.random() < 0.7])
    write_latlon(out, "ngll31", [(25.0 * i, 25.0 * j) for i in range(31) for j in range(31)])
    pts = []
    for radius, k in ((500, 300), (1000, 500), (1500, 700)):
        pts += [(radius * math.cos(t) + r.uniform(-3, 3), radius * math.sin(t) + r.uniform(-3, 3))
                for t in (r.uniform(0, 2 * math.pi) for _ in range(k))]
    write(out, "nrings", pts)
    write(out, "nring1500", [(2000 * math.cos(t) + r.gauss(0, 10), 2000 * math.sin(t) + r.gauss(0, 10))
                             for t in (r.uniform(0, 2 * math.pi) for _ in range(1500))])
    write(out, "ncorrL", [(r.uniform(0, 3000), r.uniform(0, 40)) for _ in range(600)] +
          [(r.uniform(0, 40), r.uniform(40, 3000)) for _ in range(600)])
    write(out, "ncorr1000", [(r.uniform(0, 3000), r.uniform(0, 30)) for _ in range(1000)])
    centres = [(r.uniform(0, 8000), r.uniform(0, 8000)) for _ in range(25)]
    write(out, "nc1500", [(c[0] + r.gauss(0, 80), c[1] + r.gauss(0, 80)) for c in (r.choice(centres) for _ in range(1500))])
    centres = [(r.uniform(0, 4000), r.uniform(0, 4000)) for _ in range(8)]
    write_latlon(out, "nc600ll", [(c[0] + r.gauss(0, 50), c[1] + r.gauss(0, 50)) for c in (r.choice(centres) for _ in range(600))])
    for name, n, side, seed in (("ub2000", 2000, 4000, 71), ("uc2000", 2000, 4000, 72), ("ub1500", 1500, 3500, 73),
                                ("ub2500", 2500, 4500, 74)):  # the open-route check
        r = random.Random(seed)
        write(out, name, [(r.uniform(0, side), r.uniform(0, side)) for _ in range(n)])
    # the race's limit: a corridor and a grid at 3000 and 5000 sites, and 10 000 uniform sites
    for seed, corridor, n, length, width, grid, columns, rows in ((3003, "corr3k", 3000, 15000, 80, "g54", 54, 55),
                                                                  (5005, "corr5k", 5000, 25000, 100, "g70", 70, 70)):
        r = random.Random(seed)
        write(out, corridor, [(r.uniform(0, length), r.uniform(0, width)) for _ in range(n)])
        write(out, grid, [(20.0 * i + r.uniform(-1, 1), 20.0 * j + r.uniform(-1, 1)) for i in range(columns) for j in range(rows)])
    r = random.Random(4040)
    write(out, "u10k", [(r.uniform(0, 10000), r.uniform(0, 10000)) for _ in range(10000)])


if __name__ == "__main__":
    main()
