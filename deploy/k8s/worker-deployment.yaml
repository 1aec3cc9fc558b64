# Workers are stateless: they lease jobs from the gateway and read/write everything through it.
# Scale freely: kubectl -n scanforge scale deployment/scanforge-worker --replicas=N
# (or attach a HorizontalPodAutoscaler to this Deployment).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: scanforge-worker
  namespace: scanforge
  labels:
    app.kubernetes.io/name: scanforge-worker
    app.kubernetes.io/part-of: scanforge
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: scanforge-worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: scanforge-worker
        app.kubernetes.io/part-of: scanforge
    spec:
      # On SIGTERM a worker finishes its current job or releases its lease so another worker
      # picks it up at once; allow it a minute before SIGKILL. A killed worker loses nothing,
      # its lease just expires later and the job is retried.
      terminationGracePeriodSeconds: 60
      # Workers never talk to the Kubernetes API; see gateway-statefulset.yaml.
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: worker
          image: scanforge:latest # same image as the gateway
          imagePullPolicy: IfNotPresent
          # The image's default entrypoint is the gateway.
          command: ["scanforge-worker"]
          args:
            - --gateway=scanforge-gateway:50051
            # Without --services the worker hosts every service of the build; add
            # --services=a,b to split services over Deployments. Jobs run at once:
            - --concurrency=2
            - --token_file=/run/secrets/worker_token
            - --health_listen=0.0.0.0:50052
            # With TLS on the gateway add --tls_ca=/run/tls/ca.crt (from a mounted Secret or
            # ConfigMap); the certificate must name scanforge-gateway.
          ports:
            - name: health
              containerPort: 50052
              protocol: TCP
          readinessProbe:
            grpc:
              port: 50052
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          livenessProbe:
            grpc:
              port: 50052
            initialDelaySeconds: 10
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 6
          resources:
            requests:
              cpu: "2" # one core per concurrent job
              memory: 4Gi
            limits:
              memory: 8Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: worker-token
              mountPath: /run/secrets
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: worker-token
          secret:
            secretName: scanforge-worker-token
            items:
              - key: worker_token
                path: worker_token # -> /run/secrets/worker_token
            defaultMode: 0440
        - name: tmp
          emptyDir: {}
