# scanforge on one Docker host: one gateway (owns the RocksDB store) and N stateless workers.
#
#   cd deploy
#   docker-compose up -d --build          # or: docker-compose -f deploy/docker-compose.yml ...
#   docker-compose up -d --scale worker=4 # more workers
#
# Before anything but a local trial, replace the DEVELOPMENT-ONLY tokens in ./secrets/
# (see secrets/README.md). No `version:` key: this file follows the Compose Specification,
# which docker-compose >= 1.27 and Docker Compose v2 both read.

# Both services run the same image; the build section is shared so that whichever service is
# started first builds it (the second build is a full cache hit).
x-scanforge-image: &scanforge-image
  image: scanforge:latest
  build:
    context: ..
    dockerfile: deploy/Dockerfile

services:
  gateway:
    <<: *scanforge-image
    # The image's ENTRYPOINT is already scanforge-gateway; it is spelled out here (and the
    # flags given as `command`) so the resulting command line is explicit and does not depend
    # on the image default.
    entrypoint: ["scanforge-gateway"]
    command:
      - --listen=0.0.0.0:50051
      - --data_dir=/data
      - --tokens_file=/run/secrets/tokens
      - --http_listen=0.0.0.0:8080
    ports:
      - "50051:50051"
      - "8080:8080"  # the web dashboard
    volumes:
      - scanforge-data:/data
    secrets:
      - tokens
    # grpc.health.v1 needs no token, so the check works with authentication on. With TLS
    # (--tls_cert/--tls_key) add --tls_ca=<ca file> to the check.
    healthcheck:
      test: ["CMD", "scanforge", "health", "--gateway=localhost:50051"]
      interval: 10s
      timeout: 5s
      retries: 3
      # Opening a large RocksDB store can take a while; failures then do not count.
      start_period: 30s
    restart: unless-stopped

  worker:
    <<: *scanforge-image
    # The image's default entrypoint is the gateway, so the worker must override it.
    entrypoint: ["scanforge-worker"]
    command:
      - --gateway=gateway:50051
      # No --services: every service of the build (ingest, ground, ...); pin a list with
      # --services=a,b to split services over workers.
      - --concurrency=2
      - --token_file=/run/secrets/worker_token
      - --health_listen=0.0.0.0:50052
    # Workers are stateless and interchangeable: no container_name and no published ports, so
    # they can be scaled (`docker-compose up -d --scale worker=N`). The health port is only
    # reached from inside the container by the healthcheck.
    deploy:
      replicas: 2
    depends_on:
      gateway:
        condition: service_healthy
    secrets:
      - worker_token
    healthcheck:
      test: ["CMD", "scanforge", "health", "--gateway=localhost:50052"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 10s
    # On SIGTERM a worker finishes its current job or releases its lease; give it the same
    # time as terminationGracePeriodSeconds in k8s/ before Docker sends SIGKILL.
    stop_grace_period: 60s
    restart: unless-stopped

volumes:
  # The gateway's store: surveys, tiles, jobs, results, blobs. Back this up.
  scanforge-data:

# Outside swarm mode, file secrets are bind-mounted read-only at /run/secrets/<name> with the
# host file's owner and mode (uid/gid/mode settings are ignored), so the files must be readable
# by uid 10001 inside the container: `chown 10001 secrets/* && chmod 0400 secrets/*` on a shared
# host, or plain mode 0644 on a single-user development box.
secrets:
  tokens:
    file: ./secrets/tokens
  worker_token:
    file: ./secrets/worker_token
