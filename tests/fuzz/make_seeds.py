#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into tests/fuzz/corpus/<target>/ (docs/robustness.md,
"Fuzzing"). Run it again after changing the op table of gl_stream.cpp (the op numbers below follow
kOps). The outputs are committed; this script only documents and regenerates them."""
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


# ---- gl_stream: byte encodings of fuzz::Input and the op numbers of kOps -------------------------
OP = dict(burst=0, immediate=3, enables=5, teximage2d=7, teximage1d=8, texsub2d=9, gettex=11, mipmap2d=12,
          scale=14, drawpixels=15, readpixels=16, bitmap=17, stipple=18, pixelmap=20, map1=22, map2=23,
          getmap=24, pointer=25, draw=27, buffer=29, getstate=30, getmisc=31, textures=32, texparams=34,
          lighting=36, fragment=38, fograster=40, matrices=42, project=44, attribs=45, pixelstate=46,
          rasterpos=48, copypixels=49, clears=50, clipplane=51, lists=52, eval=55, selfeed=57, osmesa=59)
CAP = dict(ALPHA_TEST=0, BLEND=2, COLOR_MATERIAL=8, CULL_FACE=10, DEPTH_TEST=11, FOG=13, LIGHT0=14, LIGHTING=17,
           LINE_STIPPLE=19, MAP2_VERTEX_3=37, POLYGON_STIPPLE=44, SCISSOR_TEST=46, STENCIL_TEST=47, TEXTURE_2D=49)
MODE = dict(POINTS=0, LINES=1, LINE_STRIP=2, TRIANGLES=4, TRIANGLE_STRIP=5, QUADS=7, POLYGON=9)


def f(x):
    """fuzz::Input::f32 (and f64): a value on the 1/16 grid in [-8, 8)."""
    specials = {"nan": 0, "inf": 1, "-inf": 2, "1e30": 3, "-1e30": 4}
    if isinstance(x, str):
        return [specials[x]]
    return [24, 128 + int(round(x * 16))]


def fs(*xs):
    out = []
    for x in xs:
        out += f(x)
    return out


def unit(x):
    return [int(round(x * 247))]


def i32(n):
    """fuzz::Input::i32 for 0 <= n <= 235."""
    assert 0 <= n <= 235
    return [n + 20]


def header(w=64, h=64, depth=2, stencil=4, accum=1):
    # RGBA, depth 24, stencil 8, accum 16; the buffer size
    return [0, depth, stencil, accum, w - 1, h - 1]


def burst(mode, verts, what):
    out = [OP["burst"], MODE[mode], len(verts)]
    for v in verts:
        out.append(what)
        if what & 1:
            out += sum((unit(c) for c in v["c"]), [])
        if what & 2:
            out += fs(*v["n"])
        if what & 4:
            out += fs(*v["t"])
        if what & 128:
            out += fs(*v["p"])
        else:
            out += fs(*v["p"][:3])
    out.append(0)  # glEnd
    return out


def enable(cap):
    return [OP["enables"], 0, CAP[cap]]


def clear_all():
    return [OP["clears"], 6, 5]


tri = [dict(c=(1, 0, 0, 1), n=(0, 0, 1), t=(0, 0), p=(-0.75, -0.75, 0, 1)),
       dict(c=(0, 1, 0, 1), n=(0, 0.5, 1), t=(1, 0), p=(0.75, -0.75, 0, 1)),
       dict(c=(0, 0, 1, 1), n=(0.5, 0, 1), t=(0.5, 1), p=(0, 0.75, 0, 1))]
quad = [dict(t=(0, 0), p=(-0.5, -0.5, 0)), dict(t=(1, 0), p=(0.5, -0.5, 0)),
        dict(t=(1, 1), p=(0.5, 0.5, 0)), dict(t=(0, 1), p=(-0.5, 0.5, 0))]


def gl_stream():
    lit = header() + enable("DEPTH_TEST") + enable("LIGHTING") + enable("LIGHT0") + enable("COLOR_MATERIAL") + \
        clear_all() + burst("TRIANGLES", tri, 1 | 2) + [OP["readpixels"]] + i32(0) + i32(0) + [16, 16, 8, 0, 0]
    write("gl_stream", "lit_triangle.bin", bytes(lit))

    textured = header(32, 32) + [OP["teximage2d"], 0, 0, 9, 6, 6, 0, 8, 0, 0, 7] + \
        [OP["texparams"], 0, 0, 0, 1] + [OP["texparams"], 0, 0, 1, 1] + enable("TEXTURE_2D") + \
        clear_all() + burst("QUADS", [dict(t=q["t"], p=q["p"]) for q in quad], 4) + \
        [OP["gettex"], 0, 1, 8, 0, 3]
    write("gl_stream", "textured_quad.bin", bytes(textured))

    # glNewList(1, GL_COMPILE) triangle glEndList, glCallList(1), glCallLists(3, UBYTE, {1,1,0}),
    # and list 2 calling itself until GL_MAX_LIST_NESTING.
    lists = header(16, 16) + [OP["lists"], 0, 1, 1, 0] + burst("TRIANGLES", tri, 1) + [OP["lists"], 1] + \
        [OP["lists"], 2, 1, 1] + [OP["lists"], 3, 1, 3, 1, 1, 0] + \
        [OP["lists"], 0, 1, 2, 1] + [OP["lists"], 2, 1, 2] + [OP["lists"], 1] + [OP["lists"], 2, 1, 2] + \
        [OP["lists"], 5, 1, 1] + i32(2)
    write("gl_stream", "display_lists.bin", bytes(lists))

    arrays = header(24, 24) + [OP["pointer"], 0, 0, 2, 0, 0] + [OP["enables"], 2, 0] + \
        [OP["draw"], 4, 0, 9, 0, 0] + [OP["draw"], 4, 1, 6, 0, 0, 1, 2, 3, 4, 5, 6] + \
        [OP["pointer"], 2, 2, 5, 0, 3] + [OP["enables"], 2, 2] + [OP["draw"], 5, 5, 8] + list(range(8)) + \
        [OP["buffer"], 0, 1, 9, 1, 4, 1]
    write("gl_stream", "vertex_arrays.bin", bytes(arrays))

    pixels = header(32, 32) + [OP["pixelstate"], 0, 0, 0] + [OP["rasterpos"], 0] + fs(-0.5, -0.5) + \
        [OP["drawpixels"], 16, 16, 8, 0, 9] + [OP["pixelstate"], 4] + fs(2, -1) + \
        [OP["drawpixels"], 12, 10, 11, 6, 1] + [OP["bitmap"], 16, 16] + fs(0, 0, 4, 4) + [5] + \
        [OP["copypixels"]] + i32(0) + i32(0) + i32(16) + i32(16) + [0] + \
        [OP["readpixels"]] + i32(2) + i32(3) + [20, 20, 10, 6, 0] + [OP["stipple"], 9] + enable("POLYGON_STIPPLE") + \
        burst("TRIANGLES", tri, 0)
    write("gl_stream", "pixels.bin", bytes(pixels))

    feedback = header(16, 16) + [OP["selfeed"], 0, 1, 2] + [OP["selfeed"], 2, 2] + burst("TRIANGLES", tri, 1) + \
        [OP["selfeed"], 2, 0] + [OP["selfeed"], 1, 2] + [OP["selfeed"], 2, 1] + [OP["selfeed"], 3] + \
        [OP["selfeed"], 4, 3, 1, 2, 3] + burst("POINTS", tri, 0) + [OP["selfeed"], 2, 0]
    write("gl_stream", "feedback_select.bin", bytes(feedback))

    ctrl = [(-0.5, -0.5, 0), (0.5, -0.5, 0), (-0.5, 0.5, 0), (0.5, 0.5, 0.5)]
    evals = header(16, 16) + [OP["map2"], 0, 67, 67, 5, 8] + fs(0, 1, 0, 1) + fs(*sum(ctrl, ())) + [1] + \
        enable("MAP2_VERTEX_3") + [OP["eval"], 1, 70] + fs(0, 1) + [70] + fs(0, 1) + \
        [OP["eval"], 3, 2, 8, 13, 8, 13] + [OP["getmap"], 0, 0, 0, 0]
    write("gl_stream", "evaluators.bin", bytes(evals))

    stacks = header(8, 8) + [OP["matrices"], 2, 39] + [OP["matrices"], 0, 1] + [OP["matrices"], 2, 39] + \
        [OP["matrices"], 12] + fs(1, 1, 0.5, 4) + [OP["matrices"], 3, 39] + [OP["attribs"], 0, 19, 0] + \
        [OP["attribs"], 1, 19] + [OP["attribs"], 2, 19, 0] + [OP["attribs"], 3, 19]
    write("gl_stream", "stack_overflow.bin", bytes(stacks))

    hostile = header(16, 16) + burst("TRIANGLES", [dict(p=("nan", 0, 0)), dict(p=("inf", "-inf", 0)),
                                                   dict(p=("1e30", 1, 0))], 0) + \
        [OP["fograster"], 10] + f("1e30") + burst("POINTS", tri, 0) + [OP["fograster"], 9, 1] + \
        burst("LINES", tri[:2], 0) + [OP["teximage2d"], 0, 0, 9, 22, 22, 0, 8, 0, 1] + \
        [OP["teximage2d"], 3, 0, 9, 17, 17, 0, 8, 6, 1] + [OP["fograster"], 15, 2, 2, 3, 3]  # glViewport(INT_MIN, INT_MIN, INT_MAX, INT_MAX)
    write("gl_stream", "hostile_values.bin", bytes(hostile))

    misuse = header(8, 8) + [OP["immediate"], 0, 4] + [OP["lists"], 0, 1, 3, 0] + [OP["immediate"], 1] + \
        [OP["lists"], 0, 1, 3, 0] + [OP["lists"], 0, 1, 4, 0] + [OP["lists"], 1] + [OP["lists"], 1] + \
        [OP["osmesa"], 0, 2] + burst("TRIANGLES", tri, 1) + [OP["osmesa"], 1, 0, 0, 0, 0, 2, 1, 1] + \
        [OP["osmesa"], 1, 1, 0, 3, 3] + burst("TRIANGLES", tri, 1) + [OP["osmesa"], 1, 1, 5, 7, 7, 2] + \
        [OP["osmesa"], 0, 4, 1] + [OP["osmesa"], 0, 3] + burst("TRIANGLES", tri, 1)
    write("gl_stream", "api_misuse.bin", bytes(misuse))

    mip = header(16, 16) + [OP["mipmap2d"], 0, 9, 16, 12, 8, 0, 3] + [OP["texparams"], 0, 0, 0, 5] + \
        enable("TEXTURE_2D") + burst("QUADS", [dict(t=q["t"], p=q["p"]) for q in quad], 4) + \
        [OP["scale"], 8, 9, 9, 20, 20, 0, 6, 1, 2]
    write("gl_stream", "mipmaps.bin", bytes(mip))

    state = header(16, 16) + enable("BLEND") + [OP["fragment"], 0, 6, 7] + enable("FOG") + \
        [OP["fograster"], 0, 0, 0] + enable("STENCIL_TEST") + [OP["fragment"], 6, 7] + i32(1) + [0, 0, 0, 0] + \
        [OP["fragment"], 7, 0, 2, 2] + enable("SCISSOR_TEST") + [OP["fograster"], 14] + i32(2) + i32(2) + \
        i32(10) + i32(10) + [OP["clipplane"]] + fs(1, 0, 0, 0) + [0] + burst("TRIANGLES", tri, 1) + \
        [OP["clears"], 4, 0] + f(0.5) + [OP["getstate"], 1, 0, 1] + [OP["getmisc"], 0, 2]
    write("gl_stream", "fragment_state.bin", bytes(state))


# ---- heightplot loaders -----------------------------------------------------------------------
def png(width, height, rows, bits=8, colour=0):
    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))
    raw = b"".join(b"\0" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bits, colour, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def npy(descr, shape, payload, fortran=False, version=1):
    header = "{'descr': '%s', 'fortran_order': %s, 'shape': (%s), }" % (
        descr, "True" if fortran else "False", ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else ""))
    prefix = 10 if version == 1 else 12
    pad = (64 - (prefix + len(header) + 1) % 64) % 64
    header = header + " " * pad + "\n"
    if version == 1:
        return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + payload
    return b"\x93NUMPY" + bytes([version, 0]) + struct.pack("<I", len(header)) + header.encode() + payload


def loaders():
    write("data_csv", "comma.csv", "0,0.5,1\n0.25,0.75,1\n")
    write("data_csv", "semicolon_comments.csv", "# heights\n\n1;2;3\n4;nan;6\n7;8;9\n")
    write("data_csv", "tabs.tsv", "1\t2\n3\t4\n")
    write("data_csv", "spaces_exponents.txt", "  1e3  -2.5e-3 +4\n 5 6 7\r\n8 9 10\n")
    write("data_csv", "ragged.csv", "1,2,3\n4,5\n")
    write("data_csv", "one_row.csv", "1,2,3\n")
    write("data_csv", "bad_cell.csv", "1,x\n2,3\n")
    write("data_csv", "huge_values.csv", "1e308,-1e308\ninf,1e-320\n")

    write("data_pgm", "p2.pgm", "P2\n# comment\n3 2\n255\n0 128 255\n64 32 16\n")
    write("data_pgm", "p5_8bit.pgm", b"P5\n4 2\n255\n" + bytes(range(0, 256, 32)))
    write("data_pgm", "p5_16bit.pgm", b"P5 2 2 65535\n" + struct.pack(">4H", 0, 1000, 65535, 30000))
    write("data_pgm", "p2_maxval_too_big.pgm", "P2\n2 2\n70000\n0 1 2 3\n")
    write("data_pgm", "p5_short.pgm", b"P5\n8 8\n255\n\x01\x02")
    write("data_pgm", "p2_texture_4x4.pgm", "P2\n4 4\n15\n" + "0 1 2 3\n" * 4)

    write("data_png", "grey8.png", png(3, 2, [bytes([0, 128, 255]), bytes([1, 2, 3])]))
    write("data_png", "grey16.png", png(2, 2, [struct.pack(">2H", 0, 65535), struct.pack(">2H", 1234, 4321)], bits=16))
    write("data_png", "grey_alpha.png", png(2, 2, [bytes([10, 255, 20, 128]), bytes([30, 0, 40, 255])], colour=4))
    write("data_png", "rgb.png", png(2, 2, [bytes([1, 2, 3] * 2), bytes([4, 5, 6] * 2)], colour=2))
    write("data_png", "texture_4x4.png", png(4, 4, [bytes([0, 85, 170, 255])] * 4))
    write("data_png", "truncated.png", png(16, 16, [bytes(16)] * 16)[:60])

    write("data_npy", "f8.npy", npy("<f8", (2, 3), struct.pack("<6d", 0, 0.5, 1, 1.5, 2, float("nan"))))
    write("data_npy", "f4_fortran.npy", npy("<f4", (2, 2), struct.pack("<4f", 1, 2, 3, 4), fortran=True))
    write("data_npy", "big_endian_i2.npy", npy(">i2", (2, 2), struct.pack(">4h", -1, 2, -3, 4)))
    write("data_npy", "u1_v2.npy", npy("|u1", (3, 2), bytes([0, 1, 2, 3, 4, 5]), version=2))
    write("data_npy", "i8_v3.npy", npy("<i8", (2, 2), struct.pack("<4q", 1, -2, 3, 1 << 62), version=3))
    write("data_npy", "one_dim.npy", npy("<f8", (4,), struct.pack("<4d", 1, 2, 3, 4)))
    write("data_npy", "short_payload.npy", npy("<f8", (100, 100), b"\0" * 16))


def expressions():
    for i, e in enumerate(["sin(x)*cos(y)", "x^2-y^2", "sqrt(1-x*x-y*y)", "gaussian", "peaks",
                           "exp(-(x*x+y*y))/(x+y)", "x>0 ? ln(x) : -y", "min(x,y)+max(x,y)+abs(x)",
                           "pi*e + sum(x,y,1)", "1/0", "((((x))))", "x+", "unknown(x)", "x=1"]):
        write("expression", "expr%02d.txt" % i, e)


if __name__ == "__main__":
    gl_stream()
    loaders()
    expressions()
    sys.exit(0)
