# ResNet-18 (our layout: 16 input channels, 64 px, 11 actions) forward at batch 1 in Python torch
# (Debian python3-torch, the same LibTorch 1.13 as avt), in several layouts and compilation modes.
#   python3 scripts/resnet_layouts.py [THREADS]
import time, torch, torch.nn as nn, sys
torch.set_num_threads(int(sys.argv[1]) if len(sys.argv) > 1 else 1)
class Basic(nn.Module):
    def __init__(s, i, o, st):
        super().__init__()
        s.c1=nn.Conv2d(i,o,3,st,1,bias=False); s.b1=nn.BatchNorm2d(o); s.c2=nn.Conv2d(o,o,3,1,1,bias=False); s.b2=nn.BatchNorm2d(o)
        s.down = nn.Sequential(nn.Conv2d(i,o,1,st,bias=False), nn.BatchNorm2d(o)) if st!=1 or i!=o else None
    def forward(s,x):
        y=torch.relu(s.b1(s.c1(x))); y=s.b2(s.c2(y)); return torch.relu(y+(s.down(x) if s.down is not None else x))
def resnet18(inc=16, n=11):
    layers=[nn.Conv2d(inc,64,7,2,3,bias=False), nn.BatchNorm2d(64), nn.ReLU(), nn.MaxPool2d(3,2,1)]
    i=64
    for o,st in [(64,1),(128,2),(256,2),(512,2)]:
        layers += [Basic(i,o,st), Basic(o,o,1)]; i=o
    layers += [nn.AdaptiveAvgPool2d(1), nn.Flatten(), nn.Linear(512,n)]
    return nn.Sequential(*layers).eval()
def bench(m, x, label, reps=60):
    with torch.inference_mode():
        for _ in range(10): m(x)
        ts=[]
        for _ in range(reps):
            t=time.perf_counter(); m(x); ts.append(time.perf_counter()-t)
    ts.sort(); print(f"{label:40s} median {ts[len(ts)//2]*1e3:6.2f} ms")
m=resnet18(); x=torch.rand(1,16,64,64)
bench(m,x,"plain")
mcl=resnet18(); mcl.load_state_dict(m.state_dict()); mcl=mcl.to(memory_format=torch.channels_last)
bench(mcl,x.contiguous(memory_format=torch.channels_last),"channels_last")
with torch.no_grad():
    s=torch.jit.freeze(torch.jit.script(resnet18().eval()))
bench(s,x,"jit.freeze (BN folded)")
o=torch.jit.optimize_for_inference(torch.jit.script(resnet18().eval()))
bench(o,x,"optimize_for_inference (mkldnn)")
torch.backends.mkldnn.enabled=False
bench(m,x,"plain, mkldnn off")
torch.backends.mkldnn.enabled=True
import torch.utils.mkldnn as mk
mm = mk.to_mkldnn(resnet18())
class W(nn.Module):
    def __init__(s, m): super().__init__(); s.m=m
    def forward(s, x): return s.m(x.to_mkldnn()).to_dense()
try:
    bench(W(mm), x, "utils.mkldnn.to_mkldnn")
except Exception as e: print("to_mkldnn failed", e)
