#!/usr/bin/python3
"""Writes the seeds of fuzz_remote: one Watch update of each kind the engine sends, small.
Run with the protocol's Python modules on the path (the build makes them in
tests/remote/python):  PYTHONPATH=build/ci/tests/remote/python tests/fuzz/seeds/remote/make-seeds.py"""
import os
import struct
import zlib

import engine_pb2 as pb

here = os.path.dirname(os.path.abspath(__file__))


def png_gray(w, h, pixels):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    rows = b"".join(b"\0" + bytes(pixels[r * w:(r + 1) * w]) for r in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def value(name, *views, type_="image", description="a value"):
    u = pb.Update()
    u.value.port = "block." + name
    u.value.type = type_
    u.value.description = description
    u.value.stamp.valid = True
    u.value.stamp.ns = 1_700_000_000_000_000_000
    for v in views:
        u.value.views.append(v)
    return u


def write(name, u):
    with open(os.path.join(here, name + ".bin"), "wb") as f:
        f.write(u.SerializeToString())


raw = pb.View(kind="image", image=pb.Image(width=4, height=3, channels=1, depth=0, encoding=pb.RAW, data=bytes(range(12))))
write("image-raw", value("raw", raw))
png = pb.View(kind="image", image=pb.Image(width=4, height=3, channels=1, depth=0, encoding=pb.PNG, data=png_gray(4, 3, list(range(12)))))
write("image-png", value("png", png))
write("scalar", value("n", pb.View(kind="scalar", scalar=3.5), type_="int"))
write("text", value("t", pb.View(kind="text", text="hello"), type_="string"))
write("plot", value("p", pb.View(kind="plot", numbers=pb.Matrix(rows=1, cols=3, data=[1, 2, 3])), type_="numbers"))
write("points3d", value("m", pb.View(kind="points3d", numbers=pb.Matrix(rows=2, cols=3, data=[0, 0, 1, 1, 1, 2], depth=5)), type_="matrix"))
write("histogram", value("h", pb.View(kind="histogram", histogram=pb.Histogram(bins=[1, 4, 2], low=0, high=256)), type_="histogram"))
write("shapes", value("s", pb.View(kind="shapes", shapes=pb.Overlay(markers=[1, 2], circles=[3, 3, 1], lines=[0, 0, 4, 4],
                                                                      rects=[0, 0, 2, 2], polygons=[pb.Overlay.Polygon(points=[0, 0, 1, 0, 1, 1])], count=5)),
                      type_="contours"))
write("cloud", value("c", pb.View(kind="cloud", cloud=pb.Cloud(points=2, xyz=struct.pack("<6f", 0, 0, 1, 1, 0, 1), rgb=bytes([255, 0, 0, 0, 255, 0]))),
                     type_="pointcloud"))
write("frame", value("f", pb.View(kind="frame", frame=pb.Pose(matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])), type_="pose"))
cam = pb.Camera(intrinsics=pb.Matrix(rows=3, cols=3, data=[500, 0, 320, 0, 500, 240, 0, 0, 1]), distortion=[0.1, 0, 0, 0, 0],
                width=640, height=480, pose=pb.Pose(matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
write("camera", value("k", pb.View(kind="camera", camera=cam), type_="camera"))
table = pb.Table(columns=["a", "b"], rows=[pb.Matrix(rows=1, cols=2, data=[1, 2])], plot_column=1, note="n")
write("table", value("tb", pb.View(kind="table", table=table), type_="table"))
u = pb.Update()
u.pass_report.pass_number = 7
u.pass_report.status = "failed"
u.pass_report.blocks.append(pb.BlockState(id=1, name="b", type="T", status=pb.BLOCK_FAILED, message="m"))
u.pass_report.failures.append("b: m")
u.pass_report.feedback.append(pb.FeedbackReport(block="b", params=["x"], outcome="converged", chosen=[1], has_criterion=True, criterion=2))
write("pass", u)
u = pb.Update()
u.event.level = pb.Event.WARNING
u.event.text = "a warning"
write("event", u)
