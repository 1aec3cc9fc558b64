# scanforge container image: gateway, worker and CLI in one image.
#
# Build from the repository root (the context must be the whole repo):
#   docker build -f deploy/Dockerfile -t scanforge:latest .
#
# The default entrypoint is the gateway. Run the other binaries by overriding it, e.g.
#   docker run --rm --entrypoint scanforge-worker scanforge:latest --help
#   docker run --rm --entrypoint scanforge        scanforge:latest health --gateway=host:50051
# docker-compose.yml and k8s/ set the entrypoint explicitly for every container.

# ---------------------------------------------------------------------------------------------
# Build stage: the full Debian toolchain and -dev packages.
# ---------------------------------------------------------------------------------------------
FROM debian:bookworm AS build

# install-deps.sh is copied on its own first so that the (slow) apt layer is cached and only
# rebuilt when the dependency list changes, not on every source edit.
COPY deploy/install-deps.sh /src/deploy/install-deps.sh
WORKDIR /src
RUN bash deploy/install-deps.sh && rm -rf /var/lib/apt/lists/*

COPY . /src
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
 && cmake --build /build -j2 --target scanforge scanforge-gateway scanforge-worker

# ---------------------------------------------------------------------------------------------
# Runtime stage: shared libraries only, no compilers, no -dev packages.
# ---------------------------------------------------------------------------------------------
FROM debian:bookworm-slim AS runtime

# Debian 12 (bookworm) runtime packages matching the -dev packages of the build stage:
#   libgrpc++1.51 (pulls in libgrpc29), libprotobuf32, librocksdb7.8, libspdlog1.10, libfmt9,
#   libabsl20220623, libssl3, libzstd1; ca-certificates for TLS to the gateway.
# If a service starts linking another library (PCL, OpenCV, Embree, ...), add its runtime
# package here; the ldd check below fails the build if one is missing.
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      libgrpc++1.51 \
      libprotobuf32 \
      librocksdb7.8 \
      libspdlog1.10 \
      libfmt9 \
      libabsl20220623 \
      libssl3 \
      libzstd1 \
      libcpp-httplib0.11 \
      libpng16-16 \
      ca-certificates \
 && rm -rf /var/lib/apt/lists/*

COPY --from=build /build/gateway/scanforge-gateway /usr/local/bin/scanforge-gateway
COPY --from=build /build/worker/scanforge-worker   /usr/local/bin/scanforge-worker
COPY --from=build /build/tools/cli/scanforge       /usr/local/bin/scanforge
# The dashboard's pages, where the binaries look for them (../share/scanforge/web).
COPY --from=build /src/web                         /usr/local/share/scanforge/web

# Fail the image build, rather than the first container start, if a shared library is missing.
RUN if ldd /usr/local/bin/scanforge-gateway /usr/local/bin/scanforge-worker \
           /usr/local/bin/scanforge | grep 'not found'; then \
      echo "runtime stage is missing the shared libraries listed above" >&2; exit 1; \
    fi

# A fixed, non-root uid/gid so that Kubernetes (runAsUser/fsGroup) and host bind mounts can
# match it: 10001:10001.
RUN groupadd --system --gid 10001 scanforge \
 && useradd --system --uid 10001 --gid scanforge --home-dir /data --no-create-home \
      --shell /usr/sbin/nologin scanforge \
 && mkdir -p /data \
 && chown scanforge:scanforge /data

# The gateway's RocksDB store. Ownership is set above, before VOLUME, so that a fresh named
# volume is initialised owned by scanforge.
VOLUME /data
WORKDIR /data

USER scanforge:scanforge

# Gateway gRPC (public API, health, reflection). Workers' health port (50052) is internal only.
EXPOSE 50051

ENTRYPOINT ["scanforge-gateway"]
