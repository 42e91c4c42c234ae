# Contacts of consecutive steps (compute pair/idem/local, 12 columns: point, normal force,
# tangential force, the two ids, type): how often the type of a lasting contact changes from one
# step to the next and how far its point then moves.  /usr/bin/python3 probe.py probe.contacts
import numpy as np, collections, sys
frames=[]
for blk in open(sys.argv[1]).read().split('ITEM: TIMESTEP')[1:]:
    L=blk.split('\n'); step=int(L[1])
    i=[k for k,l in enumerate(L) if l.startswith('ITEM: ENTRIES')][0]
    rows=[[float(x) for x in l.split()] for l in L[i+1:] if l.strip()]
    frames.append((step,np.array(rows)))
print(len(frames), 'frames', len(frames[0][1]),'contacts')
names={0:'ss',1:'vv',2:'ve',3:'vf',4:'ee',5:'ef',6:'ff'}
flips=collections.Counter(); jumps=collections.defaultdict(list); same=collections.defaultdict(list); fnj=collections.defaultdict(list)
tot=0
for (s0,a),(s1,b) in zip(frames[:-1],frames[1:]):
    if s1!=s0+1: continue
    da={ (int(r[9]),int(r[10])): r for r in a}
    for r in b:
        k=(int(r[9]),int(r[10]))
        if k not in da: continue
        p=da[k]; tot+=1
        t0,t1=int(p[11]),int(r[11])
        dx=np.linalg.norm(r[0:3]-p[0:3])
        fn=np.linalg.norm(r[3:6])
        if t0!=t1:
            key=tuple(sorted((names[t0],names[t1]))); flips[key]+=1; jumps[key].append(dx)
        else: same[names[t0]].append(dx)
print('pair-steps',tot,'flips',sum(flips.values()), 'per pair-step %.4f'%(sum(flips.values())/tot))
for k,v in flips.most_common(): print(k,v,'median jump %.2e p90 %.2e max %.2e'%(np.median(jumps[k]),np.percentile(jumps[k],90),np.max(jumps[k])))
for k,v in same.items(): print('same',k,len(v),'median move %.2e p99 %.2e max %.2e'%(np.median(v),np.percentile(v,99),np.max(v)))
last=frames[-1][1]
print(collections.Counter(names[int(t)] for t in last[:,11]))
fn=np.linalg.norm(last[:,3:6],axis=1)
print('mean fn %.3g N'%fn.mean())
