import csv, math, sys, collections
def load(p):
    return {(x['bridge_id'],x['speed_kmh']):x for x in csv.DictReader(open(p))}
a=load(sys.argv[1]); b=load(sys.argv[2])
same=sum(a[k]['level']==b[k]['level'] for k in a)
within1=sum(abs(int(a[k]['level'])-int(b[k]['level']))<=1 for k in a)
d=[math.log(float(b[k]['max_ratio'])/float(a[k]['max_ratio'])) for k in a]
m=sum(d)/len(d); sd=(sum((x-m)**2 for x in d)/(len(d)-1))**0.5
print(f"cases {len(a)}; same level {same} ({100*same/len(a):.1f} %), within one {within1} ({100*within1/len(a):.1f} %)")
print(f"ln(r_new/r_old): mean {m:+.4f}, sd {sd:.4f}, max |.| {max(map(abs,d)):.3f}")
for sp in ['40','50','60','70','80']:
    ks=[k for k in a if k[1]==sp]
    oa=sum(float(a[k]['max_ratio'])>1 for k in ks); ob=sum(float(b[k]['max_ratio'])>1 for k in ks)
    ma=sum(float(a[k]['max_ratio']) for k in ks)/len(ks); mb=sum(float(b[k]['max_ratio']) for k in ks)/len(ks)
    print(f"{sp} km/h: over 100 % {oa} -> {ob}; mean {100*ma:.1f} -> {100*mb:.1f} %")
ca=collections.Counter(a[k]['level'] for k in a); cb=collections.Counter(b[k]['level'] for k in b)
print('levels old', sorted(ca.items(), key=lambda x:int(x[0]))); print('levels new', sorted(cb.items(), key=lambda x:int(x[0])))
