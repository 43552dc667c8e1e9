#!/usr/bin/env python3
"""Check an STL (ASCII or binary) for being a closed, oriented 2-manifold.

Prints one line: facets, vertices, edges, components, genus (sum over
components, from Euler's formula), volume, and the count of bad edges:
  open     = directed edge with no reverse partner (boundary / hole)
  nonmanif = undirected edge used by more than two facets
  flipped  = directed edge used twice in the same direction (orientation)
  pinch    = vertex whose ring of facets is not one single fan (two
             solids touching at a point, or along an edge seen from its ends)
Vertices are welded by exact coordinates (OpenSCAD writes shared vertices
with identical text). Exit code 0 if closed and manifold, 1 otherwise.
"""
import struct, sys
from collections import Counter, defaultdict

def read_stl(path):
    data = open(path, 'rb').read()
    tris = []
    if data[:5] == b'solid' and b'facet' in data[:1000]:
        verts = []
        for line in data.decode('ascii', 'replace').splitlines():
            t = line.split()
            if t and t[0] == 'vertex':
                verts.append((t[1], t[2], t[3]))
                if len(verts) == 3:
                    tris.append(tuple(verts)); verts = []
    else:
        n = struct.unpack('<I', data[80:84])[0]
        for i in range(n):
            off = 84 + 50 * i
            v = struct.unpack('<12f', data[off:off + 48])
            tris.append(((v[3], v[4], v[5]), (v[6], v[7], v[8]), (v[9], v[10], v[11])))
    return tris

def main(path):
    tris = read_stl(path)
    ids = {}
    def vid(p):
        if p not in ids: ids[p] = len(ids)
        return ids[p]
    faces = [tuple(vid(p) for p in t) for t in tris]
    degenerate = sum(1 for f in faces if len(set(f)) < 3)
    directed = Counter()
    for a, b, c in faces:
        for e in ((a, b), (b, c), (c, a)):
            directed[e] += 1
    undirected = Counter()
    for (a, b), k in directed.items():
        undirected[(min(a, b), max(a, b))] += k
    openE = sum(1 for (a, b), k in directed.items() if (b, a) not in directed)
    flipped = sum(1 for k in directed.values() if k > 1)
    nonman = sum(1 for k in undirected.values() if k > 2)
    # vertex links: the edges opposite each vertex must form one cycle
    link = defaultdict(list)
    for a, b, c in faces:
        link[a].append((b, c)); link[b].append((c, a)); link[c].append((a, b))
    pinch = 0
    for v, edges in link.items():
        par = {}
        def lf(x):
            while par.setdefault(x, x) != x:
                x = par[x]
            return x
        for u, w in edges:
            ru, rw = lf(u), lf(w)
            if ru != rw: par[ru] = rw
        if len({lf(u) for u, _ in edges}) > 1:
            pinch += 1
    # components over faces sharing vertices
    parent = list(range(len(ids)))
    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]; x = parent[x]
        return x
    for a, b, c in faces:
        for u in (b, c):
            ra, ru = find(a), find(u)
            if ra != ru: parent[ru] = ra
    comps = len({find(v) for f in faces for v in f})
    V, E, F = len(ids), len(undirected), len(faces)
    chi = V - E + F
    genus = (2 * comps - chi) / 2
    vol = 0.0
    P = {i: tuple(float(x) for x in p) for p, i in ids.items()}
    for a, b, c in faces:
        (x1, y1, z1), (x2, y2, z2), (x3, y3, z3) = P[a], P[b], P[c]
        vol += (x1 * (y2 * z3 - y3 * z2) - x2 * (y1 * z3 - y3 * z1) + x3 * (y1 * z2 - y2 * z1)) / 6
    ok = openE == 0 and flipped == 0 and nonman == 0 and pinch == 0 and degenerate == 0 and F > 0
    print(f"facets={F} verts={V} edges={E} components={comps} genus={genus:g} "
          f"volume={vol:.1f} open={openE} nonmanif={nonman} flipped={flipped} "
          f"pinch={pinch} degenerate={degenerate} {'OK' if ok else 'BAD'}")
    return 0 if ok else 1

if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
