#!/usr/bin/env python3
"""graincal's biaxial and triaxial against Yade's on the same packings (issue 11).

For each mode (plane strain, 3D), packing seed and particle friction: graincal writes a packing
(its `packing` test, kept in a store of its own), then the same shear test runs in graincal under
each contact-law profile (sample.packing_file) and in Yade (shear_test.py, same walls, servo goals,
strain-rate ramp and equilibrium criteria). Peak friction, E50 and Poisson's ratio come from each
curve by the same definitions (below), and the table compares every profile with Yade.

Not part of the test suite: it takes minutes per run. Run it niced, in the background, e.g.
    nice -n 10 bench/yade/run_benchmark.py --graincal build-release/app/graincal \
        --work /tmp/yade-bench > /tmp/yade-bench.log 2>&1 &

Definitions (both codes, from the raw curves; compression positive):
    peak friction  max asin((s1 - s3) / (s1 + s3)) over the curve
    E50            q50 / e50, the secant at half the peak deviator q = s1 - s3
    nu             at e50 from the lateral strain e_l: 3D nu = -e_l / e_a; plane strain
                   r = -e_l / e_a, nu = r / (1 + r) (de_x/de_y = -nu/(1 - nu))
"""

import argparse
import json
import math
import os
import sqlite3
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PROFILES = ["yade", "graincal", "liggghts"]


def run(command, log):
    with open(log, "w") as out:
        subprocess.run(command, stdout=out, stderr=subprocess.STDOUT, check=True)


def dashpot_ratio(restitution):
    """Yade's beta (fraction of critical damping on the Hertzian tangent stiffness) equal to
    graincal's dashpot 2 sqrt(5/6) |ln e| / sqrt(ln^2 e + pi^2) sqrt(S m*)."""
    if restitution >= 1:
        return 0.0
    log_e = math.log(restitution)
    return -math.sqrt(5 / 6) * log_e / math.sqrt(log_e ** 2 + math.pi ** 2)


def make_packing(args, mode, seed, folder):
    path = os.path.join(folder, "packing_%s_%d.txt" % (mode, seed))
    if os.path.exists(path):
        return path
    sample = {"seed": seed, "width_mm": args.width_mm, "height_mm": args.height_mm}
    if mode == "3d":
        sample["depth_mm"] = args.depth_mm
        sample["width_mm"] = args.width_mm_3d
        sample["height_mm"] = args.height_mm_3d
    spec = {"test": "packing", "mode": mode, "sample": sample}
    spec_path = os.path.join(folder, "packing_%s_%d.json" % (mode, seed))
    json.dump(spec, open(spec_path, "w"))
    store = os.path.join(folder, "packing_%s_%d.db" % (mode, seed))
    run([args.graincal, "run", spec_path, "--db", store, "--out", spec_path + ".out"],
        spec_path + ".log")
    data = sqlite3.connect(store).execute("SELECT data FROM packings").fetchone()[0]
    open(path, "wb").write(data if isinstance(data, bytes) else data.encode())
    return path


def packing_grains(path):
    radii = []
    for line in open(path):
        words = line.split("#")[0].split()
        if len(words) == 4:
            radii.append(float(words[3]))
    return radii


def strain_rate(args, radii):
    mean_diameter = 2 * statistics.mean(radii)
    return args.inertial_number / (mean_diameter * math.sqrt(args.density / args.confining_Pa))


def graincal_curve(args, mode, packing, friction, profile, rate, folder):
    tag = "%s_%s_%g_%s" % (mode, os.path.basename(packing)[:-4], friction, profile)
    out = os.path.join(folder, tag + ".json")
    if not os.path.exists(out):
        spec = {
            "test": "biaxial" if mode == "plane_strain" else "triaxial",
            "mode": mode,
            "material": {"friction_deg": friction, "E_MPa": args.young_Pa / 1e6,
                         "poisson": args.poisson, "density_kg_m3": args.density,
                         "restitution_normal": args.restitution,
                         "restitution_tangential": args.restitution},
            "sample": {"packing_file": os.path.abspath(packing)},
            "numerics": {"profile": profile},
            "confining_kPa": [args.confining_Pa / 1e3],
            "axial_strain_max": args.strain_max,
            "strain_rate_per_s": rate,
            "gravity": False,
            "record_every_strain": args.record_every,
        }
        spec_path = os.path.join(folder, tag + ".spec.json")
        json.dump(spec, open(spec_path, "w"))
        run([args.graincal, "run", spec_path, "--no-cache", "--out", out],
            os.path.join(folder, tag + ".log"))
    result = json.load(open(out))
    stage = result["stages"][0]
    return [{"axial_strain": r["axial_strain"], "lateral_strain": r["lateral_strain"],
             "sigma1_Pa": r["sigma1_kPa"] * 1e3, "sigma3_Pa": r["sigma3_kPa"] * 1e3}
            for r in stage_records(stage)]


def stage_records(stage):
    """The shear curve of a stage as a list of dicts, whatever way the report lays it out."""
    curve = stage["curve"]
    if isinstance(curve, list):
        return curve
    keys = list(curve.keys())
    return [dict(zip(keys, values)) for values in zip(*[curve[k] for k in keys])]


def yade_curve(args, mode, packing, friction, rate, folder):
    tag = "%s_%s_%g_yade-code" % (mode, os.path.basename(packing)[:-4], friction)
    out = os.path.join(folder, tag + ".json")
    if not os.path.exists(out):
        config = {
            "packing": os.path.abspath(packing), "mode": mode, "friction_deg": friction,
            "young_Pa": args.young_Pa, "poisson": args.poisson, "density": args.density,
            "wall_factor": 10.0, "confining_Pa": args.confining_Pa,
            "betan": dashpot_ratio(args.restitution), "betas": dashpot_ratio(args.restitution),
            "time_step_safety": 0.5, "strain_rate": rate, "strain_max": args.strain_max,
            "record_every": args.record_every / 10, "max_steps": 3000000,
            "servo_max_speed": args.servo_max_speed, "out": out,
        }
        config_path = os.path.join(folder, tag + ".config.json")
        json.dump(config, open(config_path, "w"))
        run(["yade", "-n", "-x", os.path.join(HERE, "shear_test.py"), config_path],
            os.path.join(folder, tag + ".log"))
    return json.load(open(out))["curve"]


def measures(curve, plane):
    q = [r["sigma1_Pa"] - r["sigma3_Pa"] for r in curve]
    e = [r["axial_strain"] for r in curve]
    lateral = [r["lateral_strain"] for r in curve]
    peak = max(math.degrees(math.asin((r["sigma1_Pa"] - r["sigma3_Pa"]) /
                                      (r["sigma1_Pa"] + r["sigma3_Pa"]))) for r in curve)
    top = max(range(len(q)), key=lambda k: q[k])
    half = 0.5 * (q[top] - q[0]) + q[0]
    k = next(k for k in range(1, top + 1) if q[k] >= half)
    t = (half - q[k - 1]) / (q[k] - q[k - 1]) if q[k] > q[k - 1] else 1.0
    e50 = e[k - 1] + t * (e[k] - e[k - 1])
    l50 = lateral[k - 1] + t * (lateral[k] - lateral[k - 1])
    E50 = (half - q[0]) / (e50 - e[0])
    ratio = -(l50 - lateral[0]) / (e50 - e[0])
    nu = ratio / (1 + ratio) if plane else ratio
    return {"peak_deg": peak, "E50_MPa": E50 / 1e6, "nu": nu}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--graincal", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--modes", default="plane_strain,3d")
    parser.add_argument("--seeds", default="1,2")
    parser.add_argument("--frictions", default="15,30,60")
    parser.add_argument("--profiles", default=",".join(PROFILES))
    parser.add_argument("--graincal-only", action="store_true",
                        help="run (or reuse) graincal's curves only, e.g. while Yade runs")
    parser.add_argument("--yade-only", action="store_true",
                        help="run (or reuse) the Yade curves only, e.g. while graincal builds")
    parser.add_argument("--width-mm", type=float, default=25.0)
    parser.add_argument("--height-mm", type=float, default=50.0)
    parser.add_argument("--width-mm-3d", type=float, default=12.0)
    parser.add_argument("--height-mm-3d", type=float, default=24.0)
    parser.add_argument("--depth-mm", type=float, default=12.0)
    parser.add_argument("--young-Pa", type=float, default=800e6)
    parser.add_argument("--poisson", type=float, default=0.25)
    parser.add_argument("--density", type=float, default=2600.0)
    parser.add_argument("--restitution", type=float, default=0.5)
    parser.add_argument("--confining-Pa", type=float, default=100e3)
    parser.add_argument("--inertial-number", type=float, default=1e-3)
    parser.add_argument("--strain-max", type=float, default=0.08)
    parser.add_argument("--record-every", type=float, default=0.0025)
    parser.add_argument("--servo-max-speed", type=float, default=0.05)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)

    rows = []
    for mode in args.modes.split(","):
        for seed in [int(s) for s in args.seeds.split(",")]:
            packing = make_packing(args, mode, seed, args.work)
            radii = packing_grains(packing)
            rate = strain_rate(args, radii)
            for friction in [float(f) for f in args.frictions.split(",")]:
                if args.graincal_only:
                    for profile in args.profiles.split(","):
                        ours = measures(graincal_curve(args, mode, packing, friction, profile,
                                                       rate, args.work), mode == "plane_strain")
                        print(json.dumps({"mode": mode, "seed": seed, "friction_deg": friction,
                                          "profile": profile, "graincal": ours}), flush=True)
                    continue
                try:
                    reference = measures(yade_curve(args, mode, packing, friction, rate, args.work),
                                         mode == "plane_strain")
                except (subprocess.CalledProcessError, StopIteration, ValueError) as error:
                    print("yade failed:", mode, seed, friction, error, flush=True)
                    continue
                if args.yade_only:
                    print(json.dumps({"mode": mode, "seed": seed, "friction_deg": friction,
                                      "yade": reference}), flush=True)
                    continue
                for profile in args.profiles.split(","):
                    try:
                        ours = measures(graincal_curve(args, mode, packing, friction, profile,
                                                       rate, args.work), mode == "plane_strain")
                    except (subprocess.CalledProcessError, StopIteration, ValueError,
                            KeyError) as error:
                        print("graincal failed:", mode, seed, friction, profile, error,
                              flush=True)
                        continue
                    row = {"mode": mode, "seed": seed, "grains": len(radii),
                           "friction_deg": friction, "profile": profile, "yade": reference,
                           "graincal": ours}
                    rows.append(row)
                    print(json.dumps(row), flush=True)
    json.dump(rows, open(os.path.join(args.work, "table.json"), "w"), indent=1)
    summarise(rows)


def summarise(rows):
    print("\nmode          profile   friction  d_peak(deg)  E50 ratio   d_nu   (mean over seeds; "
          "graincal - Yade)")
    keys = sorted({(r["mode"], r["profile"], r["friction_deg"]) for r in rows})
    for mode, profile, friction in keys:
        group = [r for r in rows if (r["mode"], r["profile"], r["friction_deg"]) ==
                 (mode, profile, friction)]
        dp = [r["graincal"]["peak_deg"] - r["yade"]["peak_deg"] for r in group]
        er = [r["graincal"]["E50_MPa"] / r["yade"]["E50_MPa"] for r in group]
        dn = [r["graincal"]["nu"] - r["yade"]["nu"] for r in group]

        def fmt(values):
            if len(values) < 2:
                return "%7.3f      " % values[0]
            return "%7.3f+-%-5.3f" % (statistics.mean(values),
                                      statistics.stdev(values) / math.sqrt(len(values)))
        print("%-13s %-9s %5.0f    %s %s %s" % (mode, profile, friction, fmt(dp), fmt(er),
                                                 fmt(dn)))


if __name__ == "__main__":
    sys.exit(main())
