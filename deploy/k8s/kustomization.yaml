# kubectl apply -k deploy/k8s
# The Secrets scanforge-tokens and scanforge-worker-token must exist first (see README.md);
# secrets.example.yaml is intentionally not a resource here.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: scanforge
resources:
  - namespace.yaml
  - gateway-service.yaml
  - gateway-statefulset.yaml
  - worker-deployment.yaml
# To pin the image from your registry without editing the manifests:
# images:
#   - name: scanforge
#     newName: registry.example.com/scanforge
#     newTag: "1.0.0"
