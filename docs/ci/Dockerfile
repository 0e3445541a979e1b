# glint on Debian 12, built by the README's own setup script and nothing else, for the
# Kubernetes Indexed Job recipe (k8s-indexed-job.yaml). From the repository root:
#   docker build -f docs/ci/Dockerfile -t glint .
# tests/ci_recipes_check.py holds every RUN line to scripts/setup.sh.
FROM debian:12
WORKDIR /src/glint
COPY . .
RUN scripts/setup.sh build
ENV PATH=/src/glint/build:$PATH
CMD ["glint", "--help"]
