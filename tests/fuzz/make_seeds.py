#!/usr/bin/env python3
"""Writes the fuzz seed corpora under tests/fuzz/corpus/: small valid inputs of every format and
variant the parsers accept (the fuzzer mutates them). Run again after adding a variant."""
import json
import pathlib
import struct
import zlib

here = pathlib.Path(__file__).resolve().parent
corpus = here / "corpus"


def write(target, name, data):
    folder = corpus / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data if isinstance(data, bytes) else data.encode())


# A tetrahedron: four corners, four faces.
V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]

def off(header="OFF", counts_on_own_line=True, colours=False):
    lines = [header] if counts_on_own_line else []
    counts = f"{len(V)} {len(F)} 0"
    lines.append(counts if counts_on_own_line else f"{header} {counts}")
    lines += [" ".join(map(str, v)) for v in V]
    lines += [f"3 {a} {b} {c}" + (" 255 0 0" if colours else "") for a, b, c in F]
    return "\n".join(lines) + "\n"

write("off", "tetra.off", off())
write("off", "one_line_header.off", off(counts_on_own_line=False))
write("off", "face_colours.off", off(colours=True))
write("off", "quad_and_comments.off",
      "OFF\n# a unit square\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")

write("obj", "tetra.obj", "".join(f"v {x} {y} {z}\n" for x, y, z in V)
      + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in F))
write("obj", "slashes_and_negative.obj",
      "# quad with texture coordinates and normals\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\ng square\nusemtl skin\n"
      "f 1/1/1 2/2/1 3/3/1 4/4/1\nf -4//1 -2//1 -1//1\n")

def ply_ascii():
    return ("ply\nformat ascii 1.0\ncomment tetra\nelement vertex 4\nproperty float x\n"
            "property float y\nproperty float z\nelement face 4\n"
            "property list uchar int vertex_indices\nend_header\n"
            + "".join(f"{x} {y} {z}\n" for x, y, z in V)
            + "".join(f"3 {a} {b} {c}\n" for a, b, c in F))

def ply_binary(order):
    name = "binary_little_endian" if order == "<" else "binary_big_endian"
    head = (f"ply\nformat {name} 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nelement face 4\n"
            "property list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack(order + "fffB", *v, 200) for v in V)
    body += b"".join(struct.pack(order + "Biii", 3, *f) for f in F)
    return head + body

write("ply", "tetra_ascii.ply", ply_ascii())
write("ply", "tetra_le.ply", ply_binary("<"))
write("ply", "tetra_be.ply", ply_binary(">"))

def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    w = [c[i] - a[i] for i in range(3)]
    return (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])

def stl_ascii():
    out = ["solid tetra"]
    for f in F:
        a, b, c = (V[i] for i in f)
        out.append("facet normal %g %g %g" % normal(a, b, c))
        out.append("outer loop")
        out += ["vertex %g %g %g" % p for p in (a, b, c)]
        out += ["endloop", "endfacet"]
    return "\n".join(out + ["endsolid tetra"]) + "\n"

def stl_binary(header=b"binary tetra"):
    data = header.ljust(80, b" ") + struct.pack("<I", len(F))
    for f in F:
        a, b, c = (V[i] for i in f)
        data += struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0)
    return data

write("stl", "tetra_ascii.stl", stl_ascii())
write("stl", "tetra_binary.stl", stl_binary())
write("stl", "binary_header_says_solid.stl", stl_binary(b"solid but binary"))

sidecar = json.loads((here.parent / "data/sidecar/bad-color.glint.json").read_text())
sidecar["layers"][0]["color"] = [1, 0.5, 0.25]
write("sidecar", "one_layer.glint.json", json.dumps(sidecar, indent=2) + "\n")
compact = dict(sidecar)
compact["layers"] = []
write("sidecar", "no_layers.glint.json", json.dumps(compact, separators=(",", ":")))
# Version 2: the shipped example shot, keys on the light and on several layer channels.
example = here.parent.parent / "resources/examples/bear-turntable.glint.json"
write("sidecar", "keyed_shot.glint.json", example.read_text())

def png(width, height, colour_type, channels, bit_depth=8, palette=None):
    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff))
    rows = b"".join(b"\0" + bytes((x * 37 + y * 11 + c * 53) % 256 for x in range(width)
                                  for c in range(channels)) for y in range(height))
    data = b"\x89PNG\r\n\x1a\n"
    data += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0))
    if palette:
        data += chunk(b"PLTE", palette)
    data += chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")
    return data

write("png", "rgba_4x3.png", png(4, 3, 6, 4))
write("png", "rgb_3x5.png", png(3, 5, 2, 3))
write("png", "grey_2x2.png", png(2, 2, 0, 1))
write("png", "palette_2x2.png", png(2, 2, 3, 1, palette=bytes(i * 7 % 256 for i in range(768))))
