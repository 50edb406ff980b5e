# The graded-lattice study (README.md here): each configuration's runs against the radius 100 mm runs
# with the same h and CFL factor (paired), and the noise (the sd of the 100 mm runs).
#   python3 tests/validation/lassig/graded/compare.py r40 g20 g10 ...
import json,glob,os,statistics as st,sys
base=os.path.join(os.path.dirname(os.path.abspath(__file__)), os.environ.get('BASE', ''))
def load(cfg):
    out={}
    for f in glob.glob(f'{base}/{cfg}/*.json'):
        r=json.load(open(f))['result']; out[os.path.basename(f)]=r
    return out
ref=load('r100')
for cfg in sys.argv[1:]:
    d=load(cfg)
    for v in (3100,6591):
        for k in ('v_res_mps','v_front_mps'):
            keys=sorted(x for x in d if f'v{v}_' in x and x in ref)
            a=[d[x][k] for x in keys]; b=[ref[x][k] for x in keys]
            if len(a)<2: continue
            diffs=[p-q for p,q in zip(a,b)]
            noise=st.stdev([ref[x][k] for x in ref if f'v{v}_' in x])
            mb=st.mean([ref[x][k] for x in ref if f'v{v}_' in x])
            print(f"{cfg} {v} {k}: n={len(a)} mean {st.mean(a):.0f} vs {st.mean(b):.0f} ({(st.mean(a)-st.mean(b))/st.mean(b)*100:+.1f}%), noise {noise:.0f} ({noise/mb*100:.1f}%), diffs {[round(x) for x in diffs]}, max|d| {max(map(abs,diffs)):.0f}, mean d {st.mean(diffs):+.0f} se {st.stdev(diffs)/len(diffs)**.5:.0f}")
    print('particles', next(iter(d.values()))['particles'], 'wall mean', round(st.mean(x['wall_s'] for x in d.values()),1))
