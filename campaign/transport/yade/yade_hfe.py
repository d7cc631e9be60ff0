# Steady sheet flow under a constant streamwise pressure gradient in YADE with
# HydroForceEngine (DEM coupled to the 1D vertical volume-averaged fluid of Maurin et al.
# 2015, 2018): issue 34's "second model on the same case" for surfdem (README.md here).
#
# Run with YADE 2023.02a (Debian package `yade`), one thread, e.g.
#   THETA=0.5 BED=/work/main/scenes/beds/quickstart-bed.csv HTOT_M=0.026 DURATION_S=10 \
#   DT_S=1.0880428035612404e-06 OUT=/work/yade-runs/yade-theta0.5 \
#   nice -n 10 yade -n -j1 -x yade_hfe.py
# The forcing alone (bed surface z_b and pressure gradient a for THETA), without YADE:
#   THETA=0.5 BED=... HTOT_M=0.026 FORCING_ONLY=1 python3 yade_hfe.py
# Environment:
#   THETA       Shields number tau_b / ((rho_s - rho) g D50), D50 = 1.1 mm
#   BED         surfdem bed file (kind,diameter_m,x_m,y_m,z_m): the same grains, same packing
#   HTOT_M      height of the fluid column above the bottom plane z = 0 (surfdem: slabs x 1 mm)
#   DURATION_S  simulated time from fluid and grains at rest
#   DT_S        DEM step: surfdem's for the bed (`surfdem check SCENE`, time_step.dt_s)
#   OUT         folder for flux.csv, profiles.csv, summary.json (raw output, outside the repo)
#   CELLS_PER_MM fluid cells per mm (default 18: D50/19.8, and a 1 mm slab is 18 cells)
#   COUPLE_S    fluid resolution period (default 1e-3 s), DT_FLUID_S fluid step (1e-5 s)
#   EXPO_RZ     Richardson-Zaki exponent of the engine's drag (default 3.1, Maurin 2015)
#
# Forcing. The pressure gradient -dp/dx = rho a drives the fluid on its volume fraction
# and acts on every grain as rho V a (surfdem's forcing.steady_pressure_gradient with its
# free-stream Du_f/Dt = a). HydroForceEngine 2023.02a drives its fluid by
# epsilon |gravity[0]| (fluidResolution) and applies the buoyancy -rho V gravity with the
# streamwise part kept when steadyFlow = False (action), so the engine's gravity is set to
# (-a, 0, -g) while NewtonIntegrator's stays (0, 0, -g): the fluid gets epsilon a, each grain
# +rho V a along x and rho V g upwards. (The engine's `dpdx` would drive the fluid only, not
# the grains; Maurin's gravity-driven inclined channel would need steadyFlow = True.)
#
# Bed surface (no helper file): z_b is where the initial bed's solids fraction, in bins of
# 0.1 mm, falls through 0.3, interpolated between bin centres (surfdem's bed-depth check,
# spec/bed.md; MixingOrigin::Interpolated). tau_b = rho a (HTOT - z_b) = theta (rho_s - rho) g D50.
import os, sys, csv, math, json
import time as walltime


def env(name, default=None, cast=float):
    v = os.environ.get(name)
    if v is None:
        if default is None:
            raise SystemExit('missing environment variable ' + name)
        return default
    return cast(v)


# surfdem's constants (src/constants.rs, spec/constants.md)
RHO_S = 2650.0
RHO = 1024.76
MU = 1.0766e-3
G = 9.81
D50 = 1.1e-3
LX, LY = 0.01, 0.0055            # the bed files' periodic box
K_PAIR = 1e4                     # surfdem k1 (N/m), the same for every pair and the plane
RESTITUTION = 0.6
FRICTION = 1.0
FLUX_EVERY = 0.002               # flux.csv cadence (surfdem's output_interval_s)
PROFILE_EVERY = 0.05             # profiles.csv cadence (surfdem's profile_interval_s)
Z_OFF = 0.01                     # surfdem's plane z = 0 sits at Z_OFF in the periodic cell
CELL_H = 0.1


def solids_profile(grains, dz, zmax):
    """Exact sphere-slice volumes in bins [i dz, (i+1) dz) of [0, zmax): solids fraction."""
    nb = int(round(zmax / dz))
    phi = [0.0] * nb
    for R, z in grains:
        for i in range(max(0, int((z - R) / dz)), min(nb, int((z + R) / dz) + 1)):
            a = max(i * dz - z, -R)
            b = min((i + 1) * dz - z, R)
            if b > a:
                phi[i] += math.pi * (R * R * (b - a) - (b ** 3 - a ** 3) / 3)
    return [p / (LX * LY * dz) for p in phi]


def crossing(phi, dz, level):
    """Height where phi falls through `level`, from the top down, between bin centres."""
    for i in range(len(phi) - 1, 0, -1):
        if phi[i - 1] >= level > phi[i]:
            return (i - 0.5) * dz + dz * (phi[i - 1] - level) / (phi[i - 1] - phi[i])
    return float('nan')


THETA = env('THETA')
BED = env('BED', cast=str)
HTOT = env('HTOT_M')
rows = list(csv.DictReader(open(BED)))
ZB = crossing(solids_profile([(float(r['diameter_m']) / 2, float(r['z_m'])) for r in rows], 1e-4, HTOT),
              1e-4, 0.3)
H = HTOT - ZB
A = THETA * (RHO_S - RHO) * G * D50 / (RHO * H)
if os.environ.get('FORCING_ONLY'):
    print(json.dumps({'theta': THETA, 'bed': BED, 'htot_m': HTOT, 'bed_surface_m': ZB, 'h_m': H,
                      'a_m_s2': A, 'a_x_m_s2_6dp': round(A, 6)}))
    sys.exit(0)
# The scenes and this run use the same a, rounded as written in the surfdem scene.
A = round(A, 6)
print('bed surface z_b = %.6f m, H = %.6f m, a = %.6f m/s2' % (ZB, H, A))

import numpy as np
from yade import *

DURATION = env('DURATION_S')
DT = env('DT_S')
OUT = env('OUT', cast=str)
CELLS_PER_MM = int(env('CELLS_PER_MM', 18.0))
COUPLE = env('COUPLE_S', 1e-3)
DT_FLUID = env('DT_FLUID_S', 1e-5)
EXPO_RZ = env('EXPO_RZ', 3.1)
os.makedirs(OUT, exist_ok=True)
for f in ('flux.csv', 'profiles.csv', 'summary.json'):
    if os.path.exists(os.path.join(OUT, f)):
        raise SystemExit('%s already holds %s: refusing to overwrite' % (OUT, f))

# ---- contact law: YADE's linear visco-elastic law with Coulomb friction (ViscElMat, Maurin's
# choice) against surfdem's Walton-Braun hysteresis (k1 loading, k2 = k1/e^2 unloading).
# The engine takes kn_i = 2 young_i R_i per body and the pair kn = kn1 kn2 / (kn1 + kn2), so
# young_i = K_PAIR / R_i gives kn = K_PAIR for every grain pair (as surfdem's constant k1),
# ks = (2/7) kn (poisson = 2/7, surfdem's kt), and cn per pair from en = 0.6 and the pair's
# reduced mass (exact binary restitution). The plane: the engine takes the sphere's radius
# for both sides, so a plane of young K_PAIR/(D50/2) gives kn = 2 K r/(r + D50/2) (K for a
# 1.1 mm grain, 0.80-1.18 K over the bed's 0.73-1.58 mm). The plane and the fixed spheres get
# a mass of 1e3 kg (they never move), so cn is that of a grain against an immovable body (the
# engine's reduced mass m1 m2/(m1 + m2) would otherwise count their own finite mass).
O.periodic = True
O.cell.setBox(LX, LY, CELL_H)
FRICTION_ANGLE = math.atan(FRICTION)


def material(radius):
    return O.materials.append(ViscElMat(young=K_PAIR / radius, poisson=2.0 / 7.0, en=RESTITUTION, et=1.0,
                                        density=RHO_S, frictionAngle=FRICTION_ANGLE))


# The plane z = 0 is 3 x 3 fixed boxes tiling the period, each a third of the box. A `wall`
# (infinite bounds) hangs InsertionSortCollider::spatialOverlapPeri in 2023.02a as soon as a
# grain first crosses the periodic boundary (t = 0.0273 s here), and one box wider than the
# period (allowBiggerThanPeriod, as Maurin's examples) lets grains fall through it away from
# x = L/2 (README.md). Coplanar tiles meet without a step: a grain resting across a seam touches
# the second tile only within sqrt(2 r overlap) ~ 30 um of it, with that small overlap.
BOX_HALF = 0.005
plane_mat = material(D50 / 2)
plane_ids = [O.bodies.append(box(((i + 0.5) * LX / 3, (j + 0.5) * LY / 3, Z_OFF - BOX_HALF),
                                 (LX / 6, LY / 6, BOX_HALF), fixed=True, material=plane_mat))
             for i in range(3) for j in range(3)]
for i in plane_ids:
    O.bodies[i].state.mass = 1e3
mobile, fixed_ids = [], []
for r in rows:
    R = float(r['diameter_m']) / 2
    fixed = r['kind'] == 'fixed'
    i = O.bodies.append(sphere((float(r['x_m']), float(r['y_m']), float(r['z_m']) + Z_OFF), R,
                               material=material(R), fixed=fixed))
    (fixed_ids if fixed else mobile).append(i)
for i in fixed_ids:
    O.bodies[i].state.mass = 1e3
masses = np.array([O.bodies[i].state.mass for i in mobile])
radii_all = np.array([O.bodies[i].shape.radius for i in mobile + fixed_ids])

# The fluid's drag term n<f> is phi/V(radiusPart) times the volume-weighted mean drag in a
# cell. One class (enableMultiClassAverage off: an earlier draft saw it crash, not re-tested,
# and its per-class velocity sums put a whole grain in its centre's cell), with radiusPart the
# radius of the number-mean grain volume: the momentum given to the fluid is then exact when the grains of a cell feel equal
# drags. The fixed spheres enter phi and the drag average at zero velocity.
R_VOL = float(np.mean([O.bodies[i].shape.radius ** 3 for i in mobile]) ** (1.0 / 3.0))

# ---- fluid grid. fluidResolution solves nCell - 1 cells [j dz, (j + 1) dz), j < nCell - 1,
# with the top condition (iusl = 1, zero gradient: stress-free, as surfdem's top) on the
# last node, so nCell = N + 1 puts the stress-free top at N dz = HTOT (checked against the
# laminar parabola u = (a/nu)(H z - z^2/2) with H = N dz, README.md).
N = int(round(HTOT * 1e3 * CELLS_PER_MM))
DZ = HTOT / N
NCELL = N + 1

# Closures of the engine as Maurin et al. (2015): drag 0.5 rho pi r^2 (0.44 |w| + 24.4 mu/(rho D))
# (1 - phi)^-expoRZ w (the engine's C_d = 0.44 + 24.4/Re, which Maurin cite as Dallavalle's,
# with Richardson-Zaki hindrance), at the fluid velocity and phi of the cell of the grain's centre; mixing length of Li & Sawamoto (ilm = 2: l = kappa int (phiMax - phi)/phiMax dz,
# phiMax = 0.64), eddy viscosity on (iturbu = 1), fluid viscosity without an effective part
# (irheolf = 0), no lift, no turbulent fluctuations (vFluct stay 0: surfdem has no dispersion model).
hydro = HydroForceEngine(densFluid=RHO, viscoDyn=MU, zRef=Z_OFF, gravity=Vector3(-A, 0, -G),
                         deltaZ=DZ, nCell=NCELL, vCell=LX * LY * DZ, radiusPart=R_VOL,
                         expoRZ=EXPO_RZ, lift=False, steadyFlow=False, ids=mobile,
                         iturbu=1, ilm=2, iusl=1, irheolf=0, kappa=0.41, phiMax=0.64, label='hydro')

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                    [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
                    [Law2_ScGeom_ViscElPhys_Basic()]),
    hydro,
    PyRunner(command='couple()', virtPeriod=COUPLE, label='coupler'),
    PyRunner(command='measure()', virtPeriod=FLUX_EVERY, label='measurer'),
    NewtonIntegrator(damping=0.0, gravity=Vector3(0, 0, -G), label='newton'),
]
O.dt = DT

hydro.initialization()
hydro.vxFluid = [0.0] * (NCELL + 1)
hydro.averageProfile()


def couple():
    hydro.averageProfile()
    hydro.fluidResolution(COUPLE, DT_FLUID)


# Output profiles are computed here with exact sphere-slice volumes (the engine's own
# averageProfile mirrors each grain's share about the centre of its cell, a shift of up to
# dz/2 = 0.028 mm; README.md), on the fluid grid and on surfdem's 1 mm slabs.
SLAB = 1e-3
NSLAB = int(round(HTOT / SLAB))


def profiles():
    ids = mobile + fixed_ids
    pos = np.array([O.bodies[i].state.pos for i in ids])
    vel = np.array([O.bodies[i].state.vel for i in ids])
    z = pos[:, 2] - Z_OFF
    out = {}
    for name, dz, nb in (('fine', DZ, N), ('slab', SLAB, NSLAB)):
        faces = np.arange(nb + 1) * dz
        lo = np.clip(faces[None, :-1] - z[:, None], -radii_all[:, None], radii_all[:, None])
        hi = np.clip(faces[None, 1:] - z[:, None], -radii_all[:, None], radii_all[:, None])
        R = radii_all[:, None]
        v = math.pi * (R * R * (hi - lo) - (hi ** 3 - lo ** 3) / 3)      # (grains, bins)
        vol = v.sum(axis=0)
        ux = (v * vel[:, 0:1]).sum(axis=0)
        out[name] = (vol / (LX * LY * dz), np.where(vol > 0, ux / np.maximum(vol, 1e-300), 0.0))
    return out


flux_f = open(os.path.join(OUT, 'flux.csv'), 'w')
flux_f.write('t_s,q_x_kg_m_s,q_z_kg_m_s,u_top_m_s\n')
prof_f = open(os.path.join(OUT, 'profiles.csv'), 'w')
prof_f.write('t_s,grid,z_m,u_fluid_m_s,solids_fraction,grain_u_m_s,eddy_viscosity_m2_s\n')
last_profile = [-1.0]
engine_phi_max = [float('inf')]


def measure():
    t = O.time
    v = np.array([O.bodies[i].state.vel for i in mobile])
    qx = float((masses * v[:, 0]).sum() / (LX * LY))
    qz = float((masses * v[:, 2]).sum() / (LX * LY))
    uf = hydro.vxFluid
    flux_f.write('%.6f,%.6g,%.6g,%.6g\n' % (t, qx, qz, uf[N]))
    if t - last_profile[0] >= PROFILE_EVERY - 0.5 * FLUX_EVERY:
        last_profile[0] = t
        p = profiles()
        nut = hydro.turbulentViscosity
        # the Li & Sawamoto loop of fluidResolution walks down from the top to the first cell
        # with phi >= phiMax and reads out of bounds if there is none: keep the smallest max seen
        engine_phi_max[0] = min(engine_phi_max[0], max(hydro.phiPart))
        phi, ug = p['fine']
        for j in range(N):       # cell j has its velocity node vxFluid[j + 1] at its centre
            prof_f.write('%.6f,fine,%.6e,%.6g,%.6g,%.6g,%.6g\n' % (t, (j + 0.5) * DZ, uf[j + 1], phi[j], ug[j],
                                                                 0.5 * (nut[j] + nut[j + 1]) if len(nut) > j + 1 else 0.0))
        phi, ug = p['slab']
        for k in range(NSLAB):
            cells = range(k * CELLS_PER_MM, (k + 1) * CELLS_PER_MM)
            u = float(np.mean([uf[j + 1] for j in cells]))
            prof_f.write('%.6f,slab,%.6e,%.6g,%.6g,%.6g,\n' % (t, (k + 0.5) * SLAB, u, phi[k], ug[k]))
        flux_f.flush(); prof_f.flush()


nsteps = int(round(DURATION / DT))
t0 = walltime.time(); c0 = walltime.process_time()
measure()
O.run(nsteps, True)
measure()
wall_s = walltime.time() - t0; cpu_s = walltime.process_time() - c0
flux_f.close(); prof_f.close()
json.dump({'theta': THETA, 'bed': BED, 'htot_m': HTOT, 'bed_surface_m': ZB, 'h_m': H, 'a_m_s2': A,
           'duration_s': DURATION, 'dt_s': DT, 'steps': nsteps, 'ncell': NCELL, 'dz_m': DZ,
           'couple_s': COUPLE, 'dt_fluid_s': DT_FLUID, 'expo_rz': EXPO_RZ, 'radius_part_m': R_VOL,
           'mobile_grains': len(mobile), 'fixed_spheres': len(fixed_ids), 'wall_time_s': wall_s,
           'cpu_time_s': cpu_s, 'engine_phi_max_smallest': engine_phi_max[0], 'phi_max_li_sawamoto': hydro.phiMax,
           'yade_version': version},
          open(os.path.join(OUT, 'summary.json'), 'w'), indent=1)
print('done: %d steps, wall %.0f s, cpu %.0f s' % (nsteps, wall_s, cpu_s))
