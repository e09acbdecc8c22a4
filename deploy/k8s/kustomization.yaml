# The STAR services on Kubernetes: `kubectl apply -k deploy/k8s` (after creating the
# secrets, see README "Kubernetes"). The evaluation sweep is its own kustomization
# (deploy/k8s/eval), applied when a sweep should run.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: star
resources:
  - namespace.yaml
  - config.yaml
  - storage.yaml
  - postgres.yaml
  - redis.yaml
  - dispatcher.yaml
  - forecast.yaml
  - policy.yaml
  - trainer.yaml
# The image every Deployment and Job runs (deploy/Dockerfile); point it at your registry.
images:
  - name: star
    newName: star
    newTag: "0.1.0"
