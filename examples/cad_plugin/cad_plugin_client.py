#!/usr/bin/python3
"""What a CAD plugin does (Python): load vehicle.json and path.json, stream the path's poses from
the CollisionService and print the first collision.

    PYTHONPATH=GENERATED cad_plugin_client.py GATEWAY TOKEN_FILE SURVEY_ID vehicle.json path.json

GENERATED holds the message classes made by `protoc --python_out=GENERATED -I proto
scanforge/v1/collision.proto scanforge/v1/options.proto` (the build does it). Only grpcio is
needed beside them: the calls go through its generic channel methods, so no grpc_tools stubs.
"""
import sys

import grpc
from scanforge.v1 import collision_pb2

STREAM_PATH = "/scanforge.v1.CollisionService/StreamPath"


def main(argv):
    if len(argv) != 6:
        sys.stderr.write(f"usage: {argv[0]} GATEWAY TOKEN_FILE SURVEY_ID vehicle.json path.json\n")
        return 2
    gateway, token_file, survey_id, vehicle_file, path_file = argv[1:]
    with open(token_file) as f:
        token = f.read().strip()
    with open(vehicle_file) as f:
        vehicle = f.read()
    with open(path_file) as f:
        path = f.read()
    request = collision_pb2.CheckPathRequest()
    request.params.survey_id = survey_id
    request.params.vehicle = vehicle
    request.params.path = path

    with grpc.insecure_channel(gateway) as channel:
        stream_path = channel.unary_stream(
            STREAM_PATH,
            request_serializer=collision_pb2.CheckPathRequest.SerializeToString,
            response_deserializer=collision_pb2.PoseCheckResult.FromString)
        # A viewer's token is enough; an interactive plugin gives every call a deadline.
        results = stream_path(request, metadata=[("authorization", f"Bearer {token}")], timeout=60)
        poses = 0
        try:
            for result in results:
                poses += 1
                if not result.events:
                    continue
                event = result.events[0]
                name = event.zone if event.kind == "safety_zone" else event.part
                x, y, z = event.point
                print(f"first collision at pose {result.pose.index} (s = {result.pose.s:.3f} m): "
                      f"{event.kind} '{name}' at ({x:.3f}, {y:.3f}, {z:.3f})")
                results.cancel()  # the rest of the path is not needed
                return 0
        except grpc.RpcError as error:
            sys.stderr.write(f"StreamPath: {error.details()}\n")
            return 1
        print(f"no collision along {poses} poses")
        return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
