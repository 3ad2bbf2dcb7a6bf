#!/usr/bin/env python3
"""graincal on packings Yade made the Yade way (issue 21), against Yade's own test on them.

Yade makes each packing and runs its test: 3D with ../shared/yade/triax3d.py (N spheres by random
sequential addition, compacted frictionless to 10 kPa, then phi_mu on grains and walls, isotropic
100 kPa at that friction, axial strain at 2/s), plane strain with biax2d.py here (the same stages
for disks in a slab). graincal then runs the same test on the same grains (`sample.packing_file`,
the isotropic stage at the test friction, Yade's walls E = 10 E_p, 2/s, no gravity) for each
variant profile/walls/servo: a contact-law profile; the walls where Yade's stood (the file's
`# box lower .. upper ..` line) or at the grains' bounding box (the default for a file without
a box); the isotropic stage under Yade's TriaxialStressController (`numerics.servo` "yade") or
graincal's own servo. Runs are kept per friction angle, mode and seed in --work.

Peak = max asin(q / (s1 + s3)) over the curve; E50 = (q_max / 2) / e50 with e50 interpolated on
the curve from the isotropic state (0, 0), the same for both codes (triax3d.py's own E50 reads the
first record past q_max / 2 on a 0.001 strain grid, which is biased low by up to 25 % here).

Not part of the test suite (minutes per Yade run). Needs Debian's `yade` (2023.02) and python3:
    bench/yade/yade_procedure.py --graincal build-release/app/graincal --work /tmp/yade-procedure \
        --modes 3d,plane_strain --seeds 2,3,4,5,6 [--friction 60]
Yade's runs and graincal's are kept in --work and reused; the table goes to stdout and table.json.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "yade"))


def run(command, log, env=None):
    with open(log, "w") as out:
        subprocess.run(command, stdout=out, stderr=subprocess.STDOUT, check=True, env=env)


def yade_reference(args, mode, seed):
    """Yade's packing (with its box) and curve for one seed, made once."""
    tag = "%s_phi%g_seed%d" % (mode, args.friction, seed)
    out = os.path.join(args.work, "yade_%s.json" % tag)
    packing = os.path.join(args.work, "packing_%s.txt" % tag)
    if not os.path.exists(out):
        env = dict(os.environ, GRAINCAL_YADE_COMMON=args.shared)
        if mode == "3d":
            raw = packing + ".raw"
            run(["yade", "-n", "-j1", "-x", os.path.join(args.shared, "triax3d.py"), "--n",
                 str(args.grains_3d), "--phi", str(args.friction), "--rate", str(args.rate),
                 "--maxstrain", str(args.strain_max), "--seed", str(seed), "--packing-out", raw,
                 "--out", out], os.path.join(args.work, "yade_%s.log" % tag), env)
            add_box(raw, packing)
        else:
            run(["yade", "-n", "-j1", "-x", os.path.join(HERE, "biax2d.py"), "--n",
                 str(args.grains_2d), "--phi", str(args.friction), "--rate", str(args.rate),
                 "--maxstrain", str(args.strain_max), "--seed", str(seed), "--packing-out",
                 packing, "--out", out], os.path.join(args.work, "yade_%s.log" % tag), env)
    result = json.load(open(out))
    curve = [(c["e_ax"], c["s1"], c["s3"]) for c in result["curve"]]
    return packing, curve, result["iso"]["porosity"]


def add_box(raw, packing):
    """triax3d.py writes its box's size in a #meta line, centred on the grains: graincal's line."""
    lines = open(raw).read().splitlines()
    meta = json.loads([l for l in lines if l.startswith("#meta ")][0][6:])
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    for line in lines:
        words = line.split("#")[0].split()
        if len(words) == 4:
            x = [float(w) for w in words]
            for a in range(3):
                lo[a] = min(lo[a], x[a] - x[3])
                hi[a] = max(hi[a], x[a] + x[3])
    centre = [0.5 * (lo[a] + hi[a]) for a in range(3)]
    lower = [centre[a] - 0.5 * meta["box"][a] for a in range(3)]
    upper = [centre[a] + 0.5 * meta["box"][a] for a in range(3)]
    with open(packing, "w") as out:
        out.write("# box lower %.17g %.17g %.17g upper %.17g %.17g %.17g\n" % (*lower, *upper))
        out.write("\n".join(lines) + "\n")


def without_box(packing):
    path = packing[:-4] + "_nobox.txt"
    if not os.path.exists(path):
        with open(path, "w") as out:
            out.writelines(l for l in open(packing) if not l.startswith("# box "))
    return path


def graincal_curve(args, mode, seed, packing, profile, walls, servo):
    tag = "%s_phi%g_seed%d_%s_%s" % (mode, args.friction, seed, profile, walls)
    if servo != "graincal":
        tag += "_servo-" + servo
    out = os.path.join(args.work, "graincal_%s.json" % tag)
    if not os.path.exists(out):
        spec = {"test": "triaxial" if mode == "3d" else "biaxial", "mode": mode,
                "material": {"friction_deg": args.friction, "E_MPa": 800, "poisson": 0.25,
                             "density_kg_m3": 2600, "restitution_normal": 0.5,
                             "restitution_tangential": 0.5},
                "walls": {"stiffness_factor": 10},
                "sample": {"packing_file": os.path.abspath(
                    packing if walls == "yade_box" else without_box(packing))},
                "numerics": {"profile": profile, "servo": servo},
                "confining_kPa": [100], "axial_strain_max": args.strain_max,
                "strain_rate_per_s": args.rate, "gravity": False,
                "record_every_strain": 0.0005, "unload_reload_at_peak_fraction": 0}
        spec_path = os.path.join(args.work, "graincal_%s.spec.json" % tag)
        json.dump(spec, open(spec_path, "w"), indent=1)
        run([args.graincal, "run", spec_path, "--no-cache", "--out", out],
            os.path.join(args.work, "graincal_%s.log" % tag))
    stage = json.load(open(out))["stages"][0]
    curve = stage["curve"]
    if not isinstance(curve, list):
        keys = list(curve.keys())
        curve = [dict(zip(keys, values)) for values in zip(*[curve[k] for k in keys])]
    return ([(r["axial_strain"], r["sigma1_kPa"] * 1e3, r["sigma3_kPa"] * 1e3) for r in curve],
            stage["isotropic"]["porosity"])


def measures(curve):
    q = [s1 - s3 for _, s1, s3 in curve]
    peak = max(math.degrees(math.asin((s1 - s3) / (s1 + s3))) for _, s1, s3 in curve)
    top = max(range(len(q)), key=lambda k: q[k])
    half = 0.5 * q[top]
    strains, deviators = [0.0] + [e for e, _, _ in curve], [0.0] + q
    k = next(k for k in range(1, top + 2) if deviators[k] >= half)
    rise = deviators[k] - deviators[k - 1]
    t = (half - deviators[k - 1]) / rise if rise > 0 else 1.0
    e50 = strains[k - 1] + t * (strains[k] - strains[k - 1])
    return {"peak_deg": peak, "E50_MPa": half / e50 / 1e6}


def mean_se(values):
    if len(values) < 2:
        return "%.3f" % values[0]
    return "%.3f ± %.3f" % (statistics.mean(values),
                            statistics.stdev(values) / math.sqrt(len(values)))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--graincal", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--shared", default=SHARED, help="folder of triax3d.py and common.py")
    parser.add_argument("--modes", default="3d,plane_strain")
    parser.add_argument("--seeds", default="2,3,4")
    parser.add_argument("--variants", default="yade/yade_box/yade,yade/yade_box/graincal,"
                        "yade/bounding_box/graincal,graincal/yade_box/yade,liggghts/yade_box/yade",
                        help="profile/walls/servo: walls yade_box (where Yade's stood) or "
                        "bounding_box (the grains'); servo yade (TriaxialStressController's) or "
                        "graincal")
    parser.add_argument("--friction", type=float, default=30.0)
    parser.add_argument("--rate", type=float, default=2.0)
    parser.add_argument("--strain-max", type=float, default=0.06)
    parser.add_argument("--grains-3d", type=int, default=1700)
    parser.add_argument("--grains-2d", type=int, default=800)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    rows = []
    for mode in args.modes.split(","):
        for seed in [int(s) for s in args.seeds.split(",")]:
            packing, curve, porosity = yade_reference(args, mode, seed)
            reference = measures(curve)
            for variant in args.variants.split(","):
                profile, walls, servo = variant.split("/")
                ours, ours_porosity = graincal_curve(args, mode, seed, packing, profile, walls,
                                                     servo)
                row = {"mode": mode, "seed": seed, "profile": profile, "walls": walls,
                       "servo": servo, "yade": reference, "yade_isotropic_porosity": porosity,
                       "graincal": measures(ours), "graincal_isotropic_porosity": ours_porosity}
                rows.append(row)
                print(json.dumps(row), flush=True)
    json.dump(rows, open(os.path.join(args.work, "table.json"), "w"), indent=1)
    print("\n| mode | profile | walls | servo | packings | Yade peak (°) | Yade E50 (MPa) | "
          "Δ peak (°) | E50 ratio |\n|---|---|---|---|---|---|---|---|---|")
    for key in sorted({(r["mode"], r["profile"], r["walls"], r["servo"]) for r in rows}):
        group = [r for r in rows if (r["mode"], r["profile"], r["walls"], r["servo"]) == key]
        print("| %s | %s | %s | %s | %d | %s | %s | %s | %s |" % (
            *key, len(group), mean_se([r["yade"]["peak_deg"] for r in group]),
            mean_se([r["yade"]["E50_MPa"] for r in group]),
            mean_se([r["graincal"]["peak_deg"] - r["yade"]["peak_deg"] for r in group]),
            mean_se([r["graincal"]["E50_MPa"] / r["yade"]["E50_MPa"] for r in group])))


if __name__ == "__main__":
    sys.exit(main())
