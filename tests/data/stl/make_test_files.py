#!/usr/bin/env python3
# Writes the small STL test files of this folder (run from here). They are also the fuzzer's
# seed corpus (tests/fuzz). The unit cube, outward facing, two triangles per side.
import struct
V = [(0,0,0),(1,0,0),(1,1,0),(0,1,0),(0,0,1),(1,0,1),(1,1,1),(0,1,1)]
faces = [((0,3,2,1),(0,0,-1)),((4,5,6,7),(0,0,1)),((0,1,5,4),(0,-1,0)),((2,3,7,6),(0,1,0)),
         ((1,2,6,5),(1,0,0)),((0,4,7,3),(-1,0,0))]
cube = []
for (a,b,c,d),n in faces:
    cube.append((n,V[a],V[b],V[c])); cube.append((n,V[a],V[c],V[d]))

def ascii(name, tris, nl='\n', upper=False, bom=False, final_nl=True):
    kw = lambda s: s.upper() if upper else s
    lines = [kw('solid')+' '+name]
    for n,a,b,c in tris:
        lines.append('  '+kw('facet normal')+' %g %g %g' % n)
        lines.append('    '+kw('outer loop'))
        for v in (a,b,c): lines.append('      '+kw('vertex')+' %g %g %g' % v)
        lines.append('    '+kw('endloop')); lines.append('  '+kw('endfacet'))
    lines.append(kw('endsolid')+' '+name)
    data = (nl.join(lines)+(nl if final_nl else '')).encode()
    return (b'\xef\xbb\xbf' if bom else b'') + data

def binary(header, tris, attrs=None):
    out = header.ljust(80, b' ')[:80] + struct.pack('<I', len(tris))
    for i,(n,a,b,c) in enumerate(tris):
        out += struct.pack('<12fH', *n, *a, *b, *c, attrs[i] if attrs else 0)
    return out

files = {
    'cube_ascii.stl': ascii('cube', cube),
    'cube_crlf_bom_upper_ascii.stl': ascii('Würfel', cube, nl='\r\n', upper=True, bom=True, final_nl=False),
    'cube_solid_header_binary.stl': binary(b'solid cube (binary, header starts with solid)', cube),
    # facets 0-1 VisCAM red, 2-3 VisCAM blue, the rest without colour
    'cube_viscam_binary.stl': binary(b'cube with VisCAM colours', cube,
        [0x8000|(31<<10) if i<2 else (0x8000|31 if i<4 else 0) for i in range(12)]),
    # Magics: part colour 10 20 30 ff, material diffuse 80 80 80 ff, specular ff.., ambient 20..
    'cube_magics_binary.stl': binary(b'COLOR=\x10\x20\x30\xff,MATERIAL=\x80\x80\x80\xff\xff\xff\xff\xff\x20\x20\x20\xff',
        cube, [31 if i<2 else 0x8000 for i in range(12)]),
    'cube_trailing_bytes_binary.stl': binary(b'cube with 7 extra bytes', cube) + b'garbage',
    'empty_binary.stl': binary(b'no facets', []),
    'two_solids_ascii.stl': ascii('first', cube[:2]) + ascii('second', cube[2:4]),
    # `facet render --show-problems` (tests/frontends/test_problem_overlay.cpp): the cube without
    # top facet 3 (a hole: 3 open edges), facet 4 in reversed order under its outward normal (its
    # normal against the vertex order, 3 inconsistent edges), facet 8 twice (a duplicate, 3
    # non-manifold edges), a facet with a repeated corner (degenerate), and beside the cube a
    # fin of two facets, the lower one's top corner on the upper one's bottom edge (a
    # T-junction; 6 open edges).
    'broken_check_ascii.stl': ascii('broken', cube[:3] + [(cube[4][0], cube[4][1], cube[4][3],
        cube[4][2])] + cube[5:] + [cube[8], ((1,0,0), (1.4,-0.2,0), (1.4,-0.2,0), (1.4,-0.2,1)),
        ((0,-1,0), (-1,0,0.4), (-0.2,0,0.4), (-0.6,0,1)),
        ((0,-1,0), (-0.6,0,0.4), (-0.9,0,0), (-0.3,0,0))]),
}
for name, data in files.items():
    open(name, 'wb').write(data)
