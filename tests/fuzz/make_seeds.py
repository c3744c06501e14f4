#!/usr/bin/env python3
"""Writes the hand-made seeds of corpus/image/ and corpus/archive/: tiny PNGs
of every colour type, bit depth and interlacing that png_codec.cpp handles,
and small archives shaped like submissions. Run again only to change them;
the output is committed."""
import io
import os
import struct
import tarfile
import zipfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def png(width, height, depth, colour, rows, interlace=0, extra=b""):
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, interlace)
    raw = b"".join(b"\0" + r for r in rows)  # filter type 0 on every row
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def write(folder, name, data):
    os.makedirs(os.path.join(HERE, "corpus", folder), exist_ok=True)
    with open(os.path.join(HERE, "corpus", folder, name), "wb") as f:
        f.write(data)


def images():
    write("image", "rgb8-2x2.png", png(2, 2, 8, 2, [bytes([255, 0, 0, 0, 255, 0])] * 2))
    write("image", "rgba16-1x2.png", png(1, 2, 16, 6, [bytes(range(8)), bytes(range(8, 16))]))
    write("image", "grey1-9x1.png", png(9, 1, 1, 0, [bytes([0b10110011, 0b10000000])]))
    write("image", "grey-alpha8-2x1.png", png(2, 1, 8, 4, [bytes([10, 255, 200, 0])]))
    plte = chunk(b"PLTE", bytes([0, 0, 0, 255, 255, 255, 255, 0, 0]))
    write("image", "palette2-3x1.png", png(3, 1, 2, 3, [bytes([0b00011000])], extra=plte))
    rows = [bytes(sum(([x * 30, y * 30, 128] for x in range(3)), [])) for y in range(3)]
    write("image", "rgb8-interlaced-3x3.png", png(3, 3, 8, 2, rows, interlace=1))
    gamma = chunk(b"gAMA", struct.pack(">I", 45455))
    write("image", "grey16-gamma-2x1.png", png(2, 1, 16, 0, [bytes([0, 1, 255, 255])], extra=gamma))


def archives():
    vert = b"#version 330 core\nlayout(location = 0) in vec3 aPosition;\n" \
           b"void main() { gl_Position = vec4(aPosition, 1.0); }\n"
    frag = b"#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0); }\n"

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("sheet1/", b"")
        z.writestr("sheet1/phong.vert", vert)
        z.writestr("sheet1/phong.frag", frag)
        z.writestr("__MACOSX/sheet1/._phong.vert", b"\0\5\26\7")
    write("archive", "folder.zip", buf.getvalue())

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_STORED) as z:
        z.writestr("phong.frag", frag)
        z.writestr("..\\escape.frag", frag)
    write("archive", "stored-escape.zip", buf.getvalue())

    def tar(mode, entries):
        buf = io.BytesIO()
        with tarfile.open(fileobj=buf, mode=mode, format=tarfile.USTAR_FORMAT) as t:
            for name, data, kind, target in entries:
                info = tarfile.TarInfo(name)
                info.type = kind
                info.mtime = 0
                if kind == tarfile.REGTYPE:
                    info.size = len(data)
                    t.addfile(info, io.BytesIO(data))
                else:
                    info.linkname = target
                    t.addfile(info)
        return buf.getvalue()

    write("archive", "nested.tar.gz", tar("w:gz", [
        ("./", b"", tarfile.DIRTYPE, ""),
        ("./sheet1/", b"", tarfile.DIRTYPE, ""),
        ("./sheet1/phong.vert", vert, tarfile.REGTYPE, ""),
        ("./sheet1/.hidden", b"x", tarfile.REGTYPE, ""),
    ]))
    write("archive", "links.tar", tar("w", [
        ("phong.frag", frag, tarfile.REGTYPE, ""),
        ("link.frag", b"", tarfile.SYMTYPE, "/etc/passwd"),
        ("hard.frag", b"", tarfile.LNKTYPE, "phong.frag"),
        ("fifo", b"", tarfile.FIFOTYPE, ""),
    ]))


images()
archives()
