#!/usr/bin/python3
"""Tunes a net that runs elsewhere: connects to an engine (inet-run NET --serve ADDRESS),
lists its blocks, sets parameters, runs one pass and saves the value of one port.

The engine's protocol is engine.proto (installed in share/imagenets/proto). Make the Python
modules from it once, with Debian's protoc and gRPC plug-in:

    protoc -I /usr/share/imagenets/proto --python_out=. --grpc_out=. \\
           --plugin=protoc-gen-grpc=/usr/bin/grpc_python_plugin engine.proto

then, with the engine running:

    ./tune.py 127.0.0.1:50051 --set threshold.value=97 --port threshold.image --out result.pgm
"""
import argparse
import sys

import grpc

import engine_pb2 as pb
import engine_pb2_grpc as rpc


def write_netpbm(image, path):
    """Writes a raw 8-bit image (1 or 3 channels, BGR as OpenCV keeps it) as PGM or PPM."""
    if image.depth != 0 or image.channels not in (1, 3) or image.encoding != pb.RAW:
        raise SystemExit(f"{path}: only raw 8-bit gray or colour images are written here")
    data = image.data
    if image.channels == 3:  # BGR to RGB
        rgb = bytearray(data)
        rgb[0::3], rgb[2::3] = data[2::3], data[0::3]
        data = bytes(rgb)
    magic = b"P5" if image.channels == 1 else b"P6"
    with open(path, "wb") as f:
        f.write(magic + b"\n%d %d\n255\n" % (image.width, image.height) + data)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("address", help="the engine: HOST:PORT or unix:/path.sock")
    ap.add_argument("--token", help="the engine's token, when it has one")
    ap.add_argument("--set", action="append", default=[], metavar="BLOCK.PARAM=VALUE")
    ap.add_argument("--port", required=True, metavar="BLOCK.PORT", help="the value to fetch after the pass")
    ap.add_argument("--out", help="write the port's image there (.pgm or .ppm)")
    args = ap.parse_args()

    metadata = [("authorization", "Bearer " + args.token)] if args.token else []
    stub = rpc.EngineStub(grpc.insecure_channel(args.address))
    try:
        net = stub.GetNet(pb.GetNetRequest(), metadata=metadata, timeout=5)
        print(f"{args.address}: {net.host}, {len(net.blocks)} blocks, {net.passes} passes so far")
        for b in net.blocks:
            print(f"  {b.name:16} {b.type:28} {pb.BlockStatus.Name(b.status)}")

        assignments = []
        for s in args.set:
            name, _, value = s.partition("=")
            assignments.append(pb.SetParametersRequest.Assignment(name=name, value=value))
        if assignments:
            stub.SetParameters(pb.SetParametersRequest(assignments=assignments), metadata=metadata, timeout=5)

        # Watch first, then run: once the stream has started, it misses nothing. The values sent
        # first are the current ones (marked `current`); the pass asked for comes after them.
        updates = stub.Watch(pb.WatchRequest(ports=[args.port], encoding=pb.RAW), metadata=metadata, timeout=60)
        started = False
        for u in updates:
            kind = u.WhichOneof("what")
            if kind == "started":
                started = True
                stub.Run(pb.RunRequest(mode=pb.RunRequest.ONCE), metadata=metadata, timeout=5)
            elif kind == "value" and started and not u.value.current:
                v = u.value
                if v.empty:
                    raise SystemExit(f"{args.port}: no value (did the block fail?)")
                print(f"{v.port} after pass {v.pass_number}: {v.description}")
                if args.out:
                    image = next((view.image for view in v.views if view.HasField("image")), None)
                    if image is None:
                        raise SystemExit(f"{args.port} is not an image")
                    write_netpbm(image, args.out)
                    print(f"wrote {args.out}")
                updates.cancel()
                return 0
    except grpc.RpcError as e:
        if e.code() == grpc.StatusCode.CANCELLED:
            return 0
        print(f"{args.address}: {e.code().name}: {e.details()}", file=sys.stderr)
        return 1
    return 1


if __name__ == "__main__":
    sys.exit(main())
