# -*- coding: utf-8 -*-
"""Plane-strain (biaxial) counterpart of ../shared/yade/triax3d.py, the Yade way:
N disks of the study grading (spheres at x = 0, blockedDOFs 'xYZ') by random sequential addition
in a loose W x H0 rectangle (solid fraction 0.45 by area), compacted frictionless by the four
y/z walls of a TriaxialStressController to 10 kPa (x walls fixed at +-DX/2, Newton damping 0.4
for this stage only), exported as x y z r with the walls' box; then phi on grains and walls,
damping 0, isotropic (y, z) 100 kPa until unbalanced < 0.01 and both wall stresses within 1 %;
then the y walls keep sigma, the z walls move at a constant strain rate to maxstrain.
Stresses over the slab DX = 1.01 d_max. Peak = max sigma1/sigma3; E50 as triax3d.py.
  yade -n -j1 -x biax2d.py --n 800 --seed 2 --packing-out P.txt --out R.json
"""
import sys, os, time, math, argparse, json
sys.path.insert(0, os.environ.get('GRAINCAL_YADE_COMMON', os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), '..', '..', '..', 'shared', 'yade')))
from common import *  # noqa

ap = argparse.ArgumentParser()
ap.add_argument('--n', type=int, default=800)
ap.add_argument('--width', type=float, default=0.025)
ap.add_argument('--phi', type=float, default=30.0)
ap.add_argument('--sigma', type=float, default=100e3)
ap.add_argument('--gen-sigma', type=float, default=10e3)
ap.add_argument('--rate', type=float, default=2.0)
ap.add_argument('--maxstrain', type=float, default=0.06)
ap.add_argument('--en', type=float, default=0.5)
ap.add_argument('--seed', type=int, default=1)
ap.add_argument('--rec', type=float, default=0.0005)
ap.add_argument('--out', required=True)
ap.add_argument('--packing-out', default=None)
ap.add_argument('--packing-in', default=None, help='a packing this script wrote: skip the generation')
ap.add_argument('--ramp', type=float, default=0.0,
                help='the axial rate climbs linearly from a tenth of --rate to --rate over this strain')
args = ap.parse_args(sys.argv[1:])
t0 = time.time()
sm, wm = make_materials(0.0)
if args.packing_in:
    lines = open(args.packing_in).read().splitlines()
    words = lines[0].split()
    assert words[:3] == ['#', 'box', 'lower'], lines[0]
    lo, hi = [float(w) for w in words[3:6]], [float(w) for w in words[7:10]]
    rows = [[float(w) for w in l.split()] for l in lines if l.strip() and not l.startswith('#')]
    radii = [r[3] for r in rows]
    area = sum(math.pi * r * r for r in radii)
    make_walls(lo[1], hi[1], lo[2], hi[2], wm, xmin=lo[0], xmax=hi[0])
    for (x, y, z, r) in rows:
        b = utils.sphere((x, y, z), r, material=sm)
        b.state.blockedDOFs = 'xYZ'
        O.bodies.append(b)
else:
    radii = psd_radii(args.n)
    area = sum(math.pi * r * r for r in radii)
    W = args.width
    H0 = area / (0.45 * W)
    make_walls(0.0, W, 0.0, H0, wm)
    for (y, z, r) in rsa_2d(radii, 0.0, W, 0.0, H0, seed=args.seed):
        b = utils.sphere((0.0, y, z), r, material=sm)
        b.state.blockedDOFs = 'xYZ'
        O.bodies.append(b)
triax = TriaxialStressController(thickness=0., stressMask=6, internalCompaction=False,
                                 strainDamping=0.9, stressDamping=0.97, label='triax')
triax.goal1 = 0.0
triax.goal2 = triax.goal3 = -args.gen_sigma
O.engines = engine_list(triax, args.en, 100, 0.3, (0, 0, 0), 0.4)
O.dt = 0.5 * utils.PWaveTimeStep()


def wall_stresses():
    sy = -0.5 * (triax.stress(2)[1] + triax.stress(3)[1])
    sz = -0.5 * (triax.stress(4)[2] + triax.stress(5)[2])
    return sy, sz


def settle(goal, unb_max, limit_s):
    t = time.time()
    while True:
        O.run(200, True)
        sy, sz = wall_stresses()
        ok = all(abs(s - goal) / goal < 0.01 for s in (sy, sz))
        unb = unbalancedForce()
        if (ok and unb < unb_max) or time.time() - t > limit_s:
            return dict(iterations=O.iter, unb=unb, stresses=[sy, sz], converged=bool(ok and unb < unb_max))


def box_now():
    lo = [O.bodies[0].state.pos[0], O.bodies[2].state.pos[1], O.bodies[4].state.pos[2]]
    hi = [O.bodies[1].state.pos[0], O.bodies[3].state.pos[1], O.bodies[5].state.pos[2]]
    return lo, hi


if args.packing_in:
    gen, porosity_gen = None, None
else:
    gen = settle(args.gen_sigma, 0.005, 900)
    lo, hi = box_now()
    porosity_gen = 1 - area / ((hi[1] - lo[1]) * (hi[2] - lo[2]))
    print('generated: %s porosity %.4f' % (gen, porosity_gen))
    with open(args.packing_out, 'w') as f:
        f.write('# box lower %.17g %.17g %.17g upper %.17g %.17g %.17g\n' % (*lo, *hi))
        f.write('#meta ' + json.dumps(dict(n=args.n, seed=args.seed, porosity=porosity_gen, generation=gen,
                                           yade=yade_version())) + '\n')
        for b in O.bodies:
            if isinstance(b.shape, Sphere):
                p = b.state.pos
                f.write('%.12e %.12e %.12e %.12e\n' % (p[0], p[1], p[2], b.shape.radius))

set_friction(args.phi)
newton.damping = 0.0
triax.goal2 = triax.goal3 = -args.sigma
iso = settle(args.sigma, 0.01, 300)
lo, hi = box_now()
iso['porosity'] = 1 - area / ((hi[1] - lo[1]) * (hi[2] - lo[2]))
print('iso: %s' % iso)
h0 = hi[2] - lo[2]
w0 = hi[1] - lo[1]
triax.stressMask = 2
triax.goal2 = -args.sigma
curve = []
next_rec = 0.0
e_ax = 0.0
while True:
    rate = args.rate if args.ramp <= 0 else args.rate * min(1.0, 0.1 + 0.9 * e_ax / args.ramp)
    triax.goal3 = -rate
    O.run(100, True)
    lo, hi = box_now()
    e_ax = -((hi[2] - lo[2]) - h0) / h0
    if e_ax >= next_rec:
        sy, sz = wall_stresses()
        curve.append(dict(e_ax=e_ax, s1=sz, s3=sy, e_lat=-((hi[1] - lo[1]) - w0) / w0, unb=unbalancedForce()))
        next_rec += args.rec
    if e_ax >= args.maxstrain:
        break
best = max(curve, key=lambda c: c['s1'] / c['s3'])
res = dict(script='biax2d.py', args=vars(args), generation=gen, porosity_gen=porosity_gen, iso=iso, curve=curve,
           peak_deg=math.degrees(math.asin((best['s1'] - best['s3']) / (best['s1'] + best['s3']))), wall_s=time.time() - t0)
write_json(args.out, res)
print('DONE peak %.2f, total %.0f s' % (res['peak_deg'], res['wall_s']))
O.pause()
