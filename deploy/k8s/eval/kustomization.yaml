# A `star eval` sweep across the cluster: an Indexed Job runs one cell of the
# (policy, fleet, seed) grid per index, each recording its runs in Postgres; then the
# aggregate Job builds the tables from the database. Edit sweep.yaml's STAR_EVAL_ARGS and
# the Job's completions together (completions = the number of cells, --of).
#   kubectl apply -k deploy/k8s/eval
#   kubectl -n star wait --for=condition=complete job/star-eval-cells --timeout=24h
#   kubectl -n star apply -f deploy/k8s/eval/aggregate.yaml
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: star
resources:
  - sweep.yaml
images:
  - name: star
    newName: star
    newTag: "0.1.0"
