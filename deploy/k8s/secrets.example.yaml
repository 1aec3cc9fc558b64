# EXAMPLE ONLY — the two Secrets the manifests expect, with DEVELOPMENT-ONLY tokens.
# Deliberately not listed in kustomization.yaml: `kubectl apply -k` would otherwise overwrite
# the real tokens with these on every apply. Create the real ones instead, e.g.:
#
#   kubectl -n scanforge create secret generic scanforge-tokens --from-file=tokens=./tokens
#   kubectl -n scanforge create secret generic scanforge-worker-token \
#     --from-file=worker_token=./worker_token
#
# or copy this file, replace every token, and `kubectl apply -f` the copy (keep it out of git).
# Token file format: one line per token, `<role> <token>`; roles viewer | operator | worker;
# tokens at least 16 characters, no whitespace; `#` lines ignored.
apiVersion: v1
kind: Secret
metadata:
  name: scanforge-tokens
  namespace: scanforge
  labels:
    app.kubernetes.io/part-of: scanforge
type: Opaque
stringData:
  tokens: |
    # DEVELOPMENT-ONLY example tokens: replace them.
    viewer   DEV-ONLY-viewer-token-replace-me
    operator DEV-ONLY-operator-token-replace-me
    worker   DEV-ONLY-worker-token-replace-me
---
apiVersion: v1
kind: Secret
metadata:
  name: scanforge-worker-token
  namespace: scanforge
  labels:
    app.kubernetes.io/part-of: scanforge
type: Opaque
stringData:
  # Must equal the `worker` token in scanforge-tokens.
  worker_token: DEV-ONLY-worker-token-replace-me
