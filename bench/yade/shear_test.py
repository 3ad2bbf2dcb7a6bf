# Yade's biaxial (plane strain) or triaxial test on a packing graincal wrote, by the procedure of
# graincal's virtual laboratory (lab/src/shear_test.cpp), so that the two codes can be
# compared grain for grain:
#   walls where graincal's packing file says (its "# box lower ... upper ..." line), the grains'
#   material with E x wall_factor for them; Hertz-Mindlin (Ip2_FrictMat_FrictMat_MindlinPhys,
#   Law2_ScGeom_MindlinPhys_Mindlin) with graincal's dashpots (betan, betas given);
#   1. isotropic: every wall servo-controlled to the confining stress until the unbalanced force
#      is below 0.01 and every wall is within 1 % of its goal;
#   2. shear: the axial walls (y in plane strain, z in 3D) at a constant axial strain rate that
#      starts at a tenth and reaches its full value at 1 % strain, the lateral ones at the
#      confining stress; no gravity, no numerical damping.
# Plane strain: sphere centres in one plane, blockedDOFs 'zXY', the out-of-plane walls fixed at
# graincal's thickness (1.01 x the largest diameter), so stresses are over the same areas.
#
# Run: yade -n -x shear_test.py config.json   (see run_benchmark.py for the fields)
# Writes config["out"]: the curve (axial and lateral strains, volumetric strain, sigma1, sigma3).

import json
import math
import sys

config = json.load(open(sys.argv[-1]))
plane = config["mode"] == "plane_strain"
axial = 1 if plane else 2
lateral = [0] if plane else [0, 1]
sigma = config["confining_Pa"]

centres, lower, upper = [], None, None
for line in open(config["packing"]):
    if line.startswith("# box lower "):
        words = line.split()
        lower = [float(w) for w in words[3:6]]
        upper = [float(w) for w in words[7:10]]
    line = line.split("#")[0].split()
    if len(line) == 4:
        centres.append([float(v) for v in line])
radii = [c[3] for c in centres]
if plane:
    thickness = 1.01 * 2 * max(radii)
    z = centres[0][2]
    lower[2], upper[2] = z - thickness / 2, z + thickness / 2

wallThickness = 0.1 * (upper[0] - lower[0])
O.materials.append(
    FrictMat(young=config["young_Pa"] * config["wall_factor"], poisson=config["poisson"],
             frictionAngle=math.radians(config["friction_deg"]), density=config["density"],
             label="walls"))
O.materials.append(
    FrictMat(young=config["young_Pa"], poisson=config["poisson"],
             frictionAngle=math.radians(config["friction_deg"]), density=config["density"],
             label="grains"))
walls = aabbWalls([Vector3(*lower), Vector3(*upper)], thickness=wallThickness, material="walls")
wallIds = O.bodies.append(walls)
for c in centres:
    b = sphere(Vector3(c[0], c[1], c[2]), c[3], material="grains")
    if plane:
        b.state.blockedDOFs = "zXY"
    O.bodies.append(b)

triax = TriaxialStressController(
    thickness=wallThickness, internalCompaction=False, stressMask=3 if plane else 7,
    goal1=-sigma, goal2=-sigma, goal3=0 if plane else -sigma,
    max_vel=config["servo_max_speed"])
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
        [Ip2_FrictMat_FrictMat_MindlinPhys(betan=config["betan"], betas=config["betas"])],
        [Law2_ScGeom_MindlinPhys_Mindlin()],
    ),
    GlobalStiffnessTimeStepper(timestepSafetyCoefficient=config["time_step_safety"],
                               timeStepUpdateInterval=50),
    triax,
    NewtonIntegrator(damping=0.0, gravity=(0, 0, 0)),
]


def extent(a):
    return (O.bodies[wallIds[2 * a + 1]].state.pos[a] - O.bodies[wallIds[2 * a]].state.pos[a] -
            wallThickness)


def stress(a):
    area = 1.0
    for b in range(3):
        if b != a:
            area *= extent(b)
    low = -O.forces.f(wallIds[2 * a])[a]
    high = O.forces.f(wallIds[2 * a + 1])[a]
    return 0.5 * (low + high) / area


history = []


def isotropicReached():
    # graincal's criteria; and, since a jammed 3D packing can sit still at an unbalanced force a
    # little above 0.01 by Yade's count, also a state that has stopped changing (the same
    # unbalanced force to 1e-4 over ten checks) with every wall at its goal.
    axes = [0, 1] if plane else [0, 1, 2]
    stressed = all(abs(stress(a) - sigma) < 0.01 * sigma for a in axes)
    history.append(unbalancedForce())
    still = len(history) > 10 and abs(history[-1] - history[-11]) < 1e-4 * history[-1]
    return stressed and (history[-1] < 0.01 or still)


O.step()
isotropicSteps = 0
goals = {0: "goal1", 1: "goal2", 2: "goal3"}
while not isotropicReached():
    O.run(200, True)
    isotropicSteps += 200
    # The controller settles a few percent off its goal on some packings; an integral on its
    # goals, with the stresses measured here as graincal measures them, removes the offset.
    for a in ([0, 1] if plane else [0, 1, 2]):
        setattr(triax, goals[a], getattr(triax, goals[a]) - 0.2 * (sigma - stress(a)))
    if isotropicSteps % 20000 == 0:
        print("isotropic", isotropicSteps, "unbalanced", unbalancedForce(), "stresses",
              [stress(a) for a in range(3)], "triax",
              [triax.stress(wallIds[2 * a + 1])[a] for a in range(3)], "dt", O.dt, flush=True)
    if isotropicSteps > config["max_steps"]:
        raise SystemExit("no isotropic equilibrium after %d steps" % isotropicSteps)

extent0 = [extent(a) for a in range(3)]
volume0 = extent0[0] * extent0[1] * (extent0[2] if not plane else 1.0)
rate = config["strain_rate"]
triax.stressMask = 1 if plane else 3
records = []


def strainNow():
    return 1.0 - extent(axial) / extent0[axial]


def setRate():
    fraction = min(max(strainNow() / 0.01, 0.1), 1.0)
    if plane:
        triax.goal2 = -rate * fraction
    else:
        triax.goal3 = -rate * fraction


def record():
    e = strainNow()
    volume = extent(0) * extent(1) * (extent(2) if not plane else 1.0)
    s3 = sum(stress(a) for a in lateral) / len(lateral)
    records.append({
        "axial_strain": e,
        "lateral_strain": sum(1.0 - extent(a) / extent0[a] for a in lateral) / len(lateral),
        "volumetric_strain": 1.0 - volume / volume0,
        "sigma1_Pa": stress(axial),
        "sigma3_Pa": s3,
    })


setRate()
record()
nextRecord = config["record_every"]
while strainNow() < config["strain_max"]:
    O.run(20, True)
    setRate()
    if strainNow() >= nextRecord:
        record()
        print("shear", O.iter, records[-1], flush=True)
        nextRecord += config["record_every"]
record()
json.dump({"isotropic_steps": isotropicSteps, "isotropic_unbalanced": history[-1], "shear_steps": O.iter, "grains": len(centres),
           "time_step": O.dt, "curve": records}, open(config["out"], "w"))
