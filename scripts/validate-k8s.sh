#!/usr/bin/env bash
# Validates the Kubernetes manifests offline (CI runs it from scripts/test.sh): every
# resource against the Kubernetes OpenAPI schemas, strictly (an unknown field fails), with
# PyPI's kubernetes-validate (installed into the project's .venv); and every
# kustomization's resources exist and are the directory's manifests, none left out.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
VERSION="1.37.0"
K8S="${K8S_VERSION:-1.30.0}" # the oldest release whose API the manifests target
[ -x .venv/bin/python ] || python3 -m venv .venv
if ! .venv/bin/python -c "import importlib.metadata as m, sys; sys.exit(m.version('kubernetes-validate') != '$VERSION')" 2>/dev/null; then
    echo "validate-k8s: installing kubernetes-validate $VERSION into .venv" >&2
    .venv/bin/pip install -q "kubernetes-validate==$VERSION"
fi
mapfile -t manifests < <(find deploy/k8s -name '*.yaml' ! -name kustomization.yaml | sort)
.venv/bin/kubernetes-validate --strict --quiet -k "$K8S" "${manifests[@]}"
.venv/bin/python - <<'PY'
import pathlib, sys, yaml
bad = []
for kustomization in sorted(pathlib.Path("deploy/k8s").rglob("kustomization.yaml")):
    listed = yaml.safe_load(kustomization.read_text()).get("resources", [])
    here = kustomization.parent
    for name in listed:
        if not (here / name).is_file():
            bad.append(f"{kustomization}: resource {name} does not exist")
    # Manifests applied by hand (documented in the kustomization's comment) start with
    # "# Applied by hand"; every other manifest must be listed.
    for manifest in sorted(here.glob("*.yaml")):
        if manifest.name == "kustomization.yaml" or manifest.name in listed:
            continue
        if not manifest.read_text().startswith("# Applied by hand"):
            bad.append(f"{kustomization}: {manifest.name} is not among its resources")
if bad:
    sys.exit("\n".join(bad))
PY
echo "validate-k8s: ${#manifests[@]} manifests valid against Kubernetes $K8S (strict)"
