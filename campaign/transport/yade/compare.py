# Issue 34: YADE/HydroForceEngine against surfdem on the steady sheet-flow case (README.md).
# What is left in Python is what needs the raw profiles.csv, which is not committed: the
# time-mean profiles, the solids-fraction crossings and sheet thickness, and the steadiness
# checks (the flux over the window's quarters beside the top slab's fluid velocity). The
# transport (the mean flux over the steady window, its block standard error, Phi, the ratios
# and the laws) is `surfdem figure campaign/transport/yade`'s table.md, made from the
# committed flux.csv files (figure.toml; spec/figures.md, "Steady").
# Reads the raw run folders (yade-thetaX, surfdem-thetaX), copies the small outputs into
# out-NAME/ (flux.csv and summary.json), writes the time-mean profiles and results.json here
# and prints the profile tables of README.md:
#   python3 campaign/transport/yade/compare.py /work/yade-runs
# Plain Python (csv, json, statistics): no numpy needed.
import csv, json, math, os, shutil, statistics, sys

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = sys.argv[1] if len(sys.argv) > 1 else '/work/yade-runs'


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def window_mean(t, q, t0, t1):
    return statistics.fmean([x for s, x in zip(t, q) if t0 <= s <= t1])


def crossing(z, phi, level):
    """Height where phi falls through level, from the top down, linear between centres."""
    for i in range(len(phi) - 1, 0, -1):
        if phi[i - 1] >= level > phi[i]:
            return z[i - 1] + (z[i] - z[i - 1]) * (phi[i - 1] - level) / (phi[i - 1] - phi[i])
    return float('nan')


def mean_profile(rows, t0, t1, zkey, phikey, extra=()):
    acc, n = {}, {}
    for r in rows:
        t = float(r['t_s'])
        if t0 <= t <= t1:
            z = round(float(r[zkey]), 9)
            a = acc.setdefault(z, [0.0] * (1 + len(extra)))
            a[0] += float(r[phikey])
            for k, key in enumerate(extra):
                a[k + 1] += float(r[key] or 0.0)
            n[z] = n.get(z, 0) + 1
    zs = sorted(acc)
    return zs, [[v / n[z] for v in acc[z]] for z in zs], max(n.values())


def run_flux(kind, folder):
    rows = read(os.path.join(folder, 'flux.csv'))
    t = [float(r['t_s']) for r in rows]
    q = [float(r['q_x_kg_m_s']) for r in rows]
    return t, q


def analyse(kind, name):
    """One run folder RUNS/name of `kind` (yade or surfdem): steadiness and profile statistics."""
    folder = os.path.join(RUNS, name)
    summ = json.load(open(os.path.join(folder, 'summary.json')))
    keep = os.path.join(HERE, 'out-' + name)       # the small outputs kept here
    os.makedirs(keep, exist_ok=True)
    for f in ('flux.csv', 'summary.json'):
        shutil.copyfile(os.path.join(folder, f), os.path.join(keep, f))
    t, q = run_flux(kind, folder)
    T = t[-1]
    # steady window: the last half (its mean flux is table.md's); the quarter before it
    q_prev = window_mean(t, q, T / 4, T / 2)
    q3 = window_mean(t, q, T / 2, 3 * T / 4)
    q4 = window_mean(t, q, 3 * T / 4, T)
    prof = read(os.path.join(folder, 'profiles.csv'))
    if kind == 'yade':
        slab = [r for r in prof if r['grid'] == 'slab']
        fine = [r for r in prof if r['grid'] == 'fine']
        zs, vals, nprof = mean_profile(slab, T / 2, T, 'z_m', 'solids_fraction', ('u_fluid_m_s', 'grain_u_m_s'))
        zf, vf, _ = mean_profile(fine, T / 2, T, 'z_m', 'solids_fraction', ('u_fluid_m_s', 'grain_u_m_s', 'eddy_viscosity_m2_s'))
        wall = summ['wall_time_s']
    else:
        zs, vals, nprof = mean_profile(prof, T / 2, T, 'z_m', 'concentration', ('u_fluid_m_s', 'grain_u_m_s'))
        zf, vf = None, None
        wall = summ.get('wall_time_s') or summ.get('wall_s')
    phi = [v[0] for v in vals]
    u_top_series = {}
    for r in (prof if kind == 'surfdem' else slab):
        if abs(float(r['z_m']) - zs[-1]) < 1e-9:
            u_top_series[float(r['t_s'])] = float(r['u_fluid_m_s'])
    ut = sorted(u_top_series.items())
    u_top_prev = statistics.fmean([u for s, u in ut if T / 4 <= s < T / 2])
    u_top = statistics.fmean([u for s, u in ut if T / 2 <= s <= T])
    u_top3 = statistics.fmean([u for s, u in ut if T / 2 <= s < 3 * T / 4])
    u_top4 = statistics.fmean([u for s, u in ut if 3 * T / 4 <= s <= T])
    d = {'duration_s': T, 'window_s': [T / 2, T], 'q_previous_quarter_kg_m_s': q_prev, 'q_third_quarter_kg_m_s': q3,
         'q_last_quarter_kg_m_s': q4, 'profiles_averaged': nprof, 'u_top_slab_m_s': u_top,
         'u_top_slab_previous_quarter_m_s': u_top_prev, 'u_top_slab_third_quarter_m_s': u_top3,
         'u_top_slab_last_quarter_m_s': u_top4, 'wall_time_s': wall,
         'z_phi_0.3_m': crossing(zs, phi, 0.3), 'z_phi_0.5_m': crossing(zs, phi, 0.5), 'z_phi_0.05_m': crossing(zs, phi, 0.05),
         'slab_z_m': zs, 'slab_phi': phi, 'slab_u_fluid_m_s': [v[1] for v in vals], 'slab_grain_u_m_s': [v[2] for v in vals]}
    d['sheet_thickness_m'] = d['z_phi_0.05_m'] - d['z_phi_0.5_m']
    if zf is not None:
        pf = [v[0] for v in vf]
        d.update({'fine_z_phi_0.3_m': crossing(zf, pf, 0.3), 'fine_z_phi_0.5_m': crossing(zf, pf, 0.5),
                  'fine_z_phi_0.05_m': crossing(zf, pf, 0.05)})
        d['fine_sheet_thickness_m'] = d['fine_z_phi_0.05_m'] - d['fine_z_phi_0.5_m']
        with open(os.path.join(keep, 'profile-mean-fine.csv'), 'w') as f:
            f.write('z_m,solids_fraction,u_fluid_m_s,grain_u_m_s,eddy_viscosity_m2_s\n')
            for z, v in zip(zf, vf):
                f.write('%.6e,%.6g,%.6g,%.6g,%.6g\n' % (z, *v))
    return d


results = {}
for theta in ('0.5', '1.0'):
    res = {}
    for kind in ('yade', 'surfdem'):
        name = '%s-theta%s' % (kind, theta)
        if not os.path.exists(os.path.join(RUNS, name, 'summary.json')):
            print('missing', name); continue
        res[kind] = analyse(kind, name)
    if 'yade' in res and 'surfdem' in res:
        y, s = res['yade'], res['surfdem']
        dphi = [a - b for a, b in zip(s['slab_phi'], y['slab_phi'])]
        i = max(range(len(dphi)), key=lambda k: abs(dphi[k]))
        rel = [abs(a - b) / b for a, b in zip(s['slab_phi'], y['slab_phi']) if b > 0.05]
        res['compare'] = {'max_abs_dphi': abs(dphi[i]), 'max_abs_dphi_z_m': y['slab_z_m'][i],
                          'max_rel_dphi_where_yade_phi_gt_0.05': max(rel)}
        with open(os.path.join(HERE, 'profile-mean-theta%s.csv' % theta), 'w') as f:
            f.write('z_m,phi_yade,phi_surfdem,u_fluid_yade_m_s,u_fluid_surfdem_m_s,grain_u_yade_m_s,grain_u_surfdem_m_s\n')
            for k, z in enumerate(y['slab_z_m']):
                f.write('%.4f,%.5f,%.5f,%.5g,%.5g,%.5g,%.5g\n' % (z, y['slab_phi'][k], s['slab_phi'][k], y['slab_u_fluid_m_s'][k],
                                                                s['slab_u_fluid_m_s'][k], y['slab_grain_u_m_s'][k], s['slab_grain_u_m_s'][k]))
    results[theta] = res

# Sensitivity and bed-depth runs (README.md, "What the gap is made of"): their profiles.
SENSITIVITY = (('surfdem', 'surfdem-theta0.5-di-felice', '0.5'), ('yade', 'yade-theta0.5-expoRZ0', '0.5'),
               ('surfdem', 'surfdem-theta0.5-slab0.25mm', '0.5'), ('surfdem', 'surfdem-theta0.5-no-added-mass', '0.5'),
               ('surfdem', 'surfdem-theta0.5-drag0.67', '0.5'),
               ('surfdem', 'surfdem-theta1.0-deep', '1.0'))
results['sensitivity'] = {}
for kind, name, theta in SENSITIVITY:
    if os.path.exists(os.path.join(RUNS, name, 'summary.json')):
        results['sensitivity'][name] = analyse(kind, name)
        results['sensitivity'][name]['theta'] = float(theta)

json.dump(results, open(os.path.join(HERE, 'results.json'), 'w'), indent=1)

print('| θ | code | q previous quarter | q 3rd / 4th quarter | u top slab: prev. quarter / 3rd / 4th | z(φ=0.3) | z(φ=0.5) | z(φ=0.05) | sheet 0.5→0.05 | wall |')
print('|---|---|---|---|---|---|---|---|---|---|')
for th, r in results.items():
    if th == 'sensitivity': continue
    for kind in ('yade', 'surfdem'):
        d = r.get(kind)
        if not d: continue
        print('| %s | %s | %.4f | %.4f / %.4f | %.3f / %.3f / %.3f | %.2f mm | %.2f mm | %.2f mm | %.2f mm | %.0f s |' % (
            th, kind, d['q_previous_quarter_kg_m_s'], d['q_third_quarter_kg_m_s'], d['q_last_quarter_kg_m_s'],
            d['u_top_slab_previous_quarter_m_s'], d['u_top_slab_third_quarter_m_s'], d['u_top_slab_last_quarter_m_s'], 1e3 * d['z_phi_0.3_m'], 1e3 * d['z_phi_0.5_m'],
            1e3 * d['z_phi_0.05_m'], 1e3 * d['sheet_thickness_m'], d['wall_time_s'] or float('nan')))
        if 'fine_z_phi_0.3_m' in d:
            print('| %s | yade (fine grid) | | | | %.2f mm | %.2f mm | %.2f mm | %.2f mm | |' % (
                th, 1e3 * d['fine_z_phi_0.3_m'], 1e3 * d['fine_z_phi_0.5_m'], 1e3 * d['fine_z_phi_0.05_m'], 1e3 * d['fine_sheet_thickness_m']))
    if 'compare' in r:
        c = r['compare']
        print('| %s | max \\|Δφ\\| (1 mm slabs) | %.3f at z = %.1f mm; max relative %.2f where φ_YADE > 0.05 |' % (
            th, c['max_abs_dphi'], 1e3 * c['max_abs_dphi_z_m'], c['max_rel_dphi_where_yade_phi_gt_0.05']))

print()
print('| run | θ | q 3rd / 4th quarter | z(φ=0.5) | z(φ=0.05) | sheet 0.5→0.05 | wall |')
print('|---|---|---|---|---|---|---|')
for name, d in results['sensitivity'].items():
    print('| %s | %.1f | %.4f / %.4f | %.2f mm | %.2f mm | %.2f mm | %.0f s |' % (
        name, d['theta'], d['q_third_quarter_kg_m_s'], d['q_last_quarter_kg_m_s'],
        1e3 * d['z_phi_0.5_m'], 1e3 * d['z_phi_0.05_m'], 1e3 * d['sheet_thickness_m'], d['wall_time_s']))
