# Everything scanforge runs in one namespace.
apiVersion: v1
kind: Namespace
metadata:
  name: scanforge
  labels:
    app.kubernetes.io/part-of: scanforge
