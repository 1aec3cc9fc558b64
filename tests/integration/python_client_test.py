"""An unmodified Python grpcio client against the real gateway: health without a token, server
reflection listing the scanforge services, and a JobService call with and without a token.

Messages are encoded by hand (they are tiny), so the test needs only python3-grpcio: no stubs
generated from our protos, which is the point of reflection.
Usage: python_client_test.py GATEWAY_BINARY
"""
import os
import subprocess
import sys
import tempfile
import time

import grpc

VIEWER = "viewer-token-0123456789"


def identity(data):
    return data


def main():
    gateway_binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        tokens = os.path.join(tmp, "tokens")
        with open(tokens, "w") as f:
            f.write(f"viewer {VIEWER}\n")
        port_file = os.path.join(tmp, "port")
        gateway = subprocess.Popen(
            [gateway_binary, "--listen=127.0.0.1:0", f"--data_dir={tmp}/data",
             f"--tokens_file={tokens}", f"--port_file={port_file}",
             "--http_listen=127.0.0.1:0"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            deadline = time.time() + 30
            while not os.path.exists(port_file):
                assert gateway.poll() is None, "gateway exited"
                assert time.time() < deadline, "gateway did not start"
                time.sleep(0.05)
            port = int(open(port_file).read())
            channel = grpc.insecure_channel(f"127.0.0.1:{port}")

            check = channel.unary_unary("/grpc.health.v1.Health/Check",
                                        request_serializer=identity,
                                        response_deserializer=identity)
            # HealthCheckResponse{status: SERVING}: field 1, varint 1.
            assert check(b"", timeout=10) == b"\x08\x01", "health is not SERVING"

            reflect = channel.stream_stream(
                "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo",
                request_serializer=identity, response_deserializer=identity)
            # ServerReflectionRequest{list_services: ""}: field 7, length 0.
            listing = b"".join(reflect(iter([b"\x3a\x00"]), timeout=10))
            for service in (b"scanforge.v1.JobService", b"scanforge.v1.DataService",
                            b"scanforge.v1.WorkerService", b"scanforge.v1.SurveyEditService",
                            b"grpc.health.v1.Health"):
                assert service in listing, f"reflection does not list {service!r}"

            list_jobs = channel.unary_unary("/scanforge.v1.JobService/List",
                                            request_serializer=identity,
                                            response_deserializer=identity)
            try:
                list_jobs(b"", timeout=10)
                raise AssertionError("List without a token was accepted")
            except grpc.RpcError as error:
                assert error.code() == grpc.StatusCode.UNAUTHENTICATED, error.code()
            assert list_jobs(b"", timeout=10,
                             metadata=[("authorization", f"Bearer {VIEWER}")]) == b""
            print("1 passed, 0 failed")
        finally:
            gateway.terminate()
            gateway.wait(timeout=30)


if __name__ == "__main__":
    main()
