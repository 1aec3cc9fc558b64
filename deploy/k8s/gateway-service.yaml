# The gateway's one endpoint, for workers and in-cluster clients: scanforge-gateway:50051
# (scanforge-gateway.scanforge.svc.cluster.local:50051 from other namespaces). To reach it from
# outside the cluster, put an Ingress/Gateway with gRPC (HTTP/2) support or a LoadBalancer
# Service in front of it, or use `kubectl port-forward`.
apiVersion: v1
kind: Service
metadata:
  name: scanforge-gateway
  namespace: scanforge
  labels:
    app.kubernetes.io/name: scanforge-gateway
    app.kubernetes.io/part-of: scanforge
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: scanforge-gateway
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      # Lets meshes and ingress controllers treat the port as HTTP/2 gRPC.
      appProtocol: grpc
    # The web dashboard (plain HTTP: terminate TLS in front of it beyond a trusted network).
    - name: http
      port: 8080
      targetPort: http
      protocol: TCP
