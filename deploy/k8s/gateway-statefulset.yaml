# The gateway owns the RocksDB store, so it is a StatefulSet of exactly one pod:
#  - replicas must stay 1: RocksDB allows one writer, and the job queue lives in that store;
#  - a StatefulSet stops the old pod before starting its replacement, so two gateways never
#    open the same volume during a rollout (a Deployment's rolling update would overlap them);
#  - the volumeClaimTemplate keeps the same PersistentVolume across restarts and rollouts.
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: scanforge-gateway
  namespace: scanforge
  labels:
    app.kubernetes.io/name: scanforge-gateway
    app.kubernetes.io/part-of: scanforge
spec:
  replicas: 1
  # The governing Service. It is the ClusterIP Service clients use, not a headless one: with a
  # single replica no per-pod DNS name is needed.
  serviceName: scanforge-gateway
  selector:
    matchLabels:
      app.kubernetes.io/name: scanforge-gateway
  template:
    metadata:
      labels:
        app.kubernetes.io/name: scanforge-gateway
        app.kubernetes.io/part-of: scanforge
    spec:
      # The gateway never talks to the Kubernetes API. Not mounting the service-account token
      # also keeps it from landing inside the /run/secrets volume below (/var/run -> /run).
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001 # user scanforge in the image
        runAsGroup: 10001
        fsGroup: 10001 # makes the data volume and the secret files readable/writable by it
        fsGroupChangePolicy: OnRootMismatch # no recursive chown of a large store on each start
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: gateway
          image: scanforge:latest # replace with your registry's image, e.g. registry/scanforge:1.2.3
          imagePullPolicy: IfNotPresent
          command: ["scanforge-gateway"]
          args:
            - --listen=0.0.0.0:50051
            - --data_dir=/data
            - --tokens_file=/run/secrets/tokens
            - --http_listen=0.0.0.0:8080 # the web dashboard and its JSON API
            # TLS: mount a kubernetes.io/tls Secret and add
            #   --tls_cert=/run/tls/tls.crt --tls_key=/run/tls/tls.key
            # (and replace the grpc probes below, which cannot speak TLS; see README.md).
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            - name: http
              containerPort: 8080
              protocol: TCP
          # Native gRPC probes (grpc.health.v1, Kubernetes >= 1.24) need no token. Opening a
          # large store can take minutes, so the startup probe holds off the liveness probe
          # for up to 10 minutes (60 x 10s).
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            failureThreshold: 60
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          livenessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 6
          # Starting points; size memory to the RocksDB block cache and the largest uploads.
          resources:
            requests:
              cpu: "1"
              memory: 2Gi
            limits:
              memory: 8Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: data
              mountPath: /data
            - name: tokens
              mountPath: /run/secrets
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tokens
          secret:
            secretName: scanforge-tokens
            items:
              - key: tokens
                path: tokens # -> /run/secrets/tokens
            defaultMode: 0440
        # readOnlyRootFilesystem: somewhere writable for temporary files.
        - name: tmp
          emptyDir: {}
  volumeClaimTemplates:
    - metadata:
        name: data
        labels:
          app.kubernetes.io/name: scanforge-gateway
          app.kubernetes.io/part-of: scanforge
      spec:
        accessModes: ["ReadWriteOnce"]
        # storageClassName: fast-ssd # default class when unset; RocksDB wants SSD-backed storage
        resources:
          requests:
            storage: 100Gi
