#!/usr/bin/env python3
"""A synthetic training set of the full offline preset's size for bench_mlp (HOMESIGHT_BENCH_MLP_SET):
52 labels x 216 rows x 789 inputs in the layout of network.yaml's four features; per label a
base (half its inputs zero), plus Gaussian noise (sigma 0.35) clipped at 0. Seeded.
  bench/mlp/synthetic_set.py OUT.bin
"""
import array
import random
import struct
import sys

random.seed(7)
L, per, C = 52, 216, 789
blocks = [("sift_bow",100),("transformed_rgb",48),("hue_saturation",16),("sprh",625)]
out = open(sys.argv[1], "wb")
out.write(b"HSMLPSET"+struct.pack("<I",1))
out.write(struct.pack("<Q",L))
for l in range(L):
    s=("obj%02d"%l).encode(); out.write(struct.pack("<Q",len(s))+s)
out.write(struct.pack("<Q",len(blocks)))
for f,b in blocks:
    s=f.encode(); out.write(struct.pack("<Q",len(s))+s+struct.pack("<i",b))
n=L*per
out.write(struct.pack("<QQ",n,C))
y=[i//per for i in range(n)]
out.write(struct.pack("<Q",n)); out.write(array.array("i",y).tobytes())
bases=[[random.random() if random.random()<0.5 else 0.0 for _ in range(C)] for _ in range(L)]
for i in range(n):
    b=bases[y[i]]
    out.write(array.array("f",[max(0.0,v+random.gauss(0,0.35)) for v in b]).tobytes())
