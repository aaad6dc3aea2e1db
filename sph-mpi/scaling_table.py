# The README table of `sph-mpi/scaling.sh` output: the median time per step of each
# configuration over its repeats. Usage: sph-mpi/scaling.sh | python3 sph-mpi/scaling_table.py
import sys, statistics, collections
rows = collections.OrderedDict()
kind = None
for line in (open(sys.argv[1]) if len(sys.argv) > 1 else sys.stdin):
    if line.startswith('#'):
        kind = 'strong' if 'strong' in line else 'weak'
        continue
    kv = dict(t.split('=', 1) for t in line.split())
    key = (kind, kv['scene'], kv['ranks'], kv['threads'], kv['particles'])
    rows.setdefault(key, []).append(kv)
print("| scaling | scene | ranks × threads | particles | s/step (median of %d) | pair interactions/s | halo/owned (max rank) | exchange B/step/rank | whole-particle B | reductions/step |" % len(next(iter(rows.values()))))
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for (kind, scene, r, t, n), runs in rows.items():
    med = statistics.median(float(k['s_per_step']) for k in runs)
    pis = statistics.median(float(k['pair_interactions_per_s']) for k in runs)
    k = runs[0]
    print(f"| {kind} | {scene} | {r} × {t} | {n} | {med*1000:.1f} ms | {pis:.3g} | {float(k['halo_over_owned_max']):.3f} | {float(k['exchange_bytes_per_step_rank_mean']):.0f} | {float(k['whole_particle_bytes_per_step_rank_mean']):.0f} | {float(k['reductions_per_step']):.2f} |")
