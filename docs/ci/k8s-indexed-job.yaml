# A golden-image suite as a Kubernetes Indexed Job: pod i runs shard i+1 of N (glint reads
# JOB_COMPLETION_INDEX; N comes from GLINT_SHARD_COUNT, which must equal completions), and
# writes its folder to a shared volume. When the Job is complete, the second Job merges the
# folders; its exit code is the suite's verdict (docs/diff.md).
#   docker build -f docs/ci/Dockerfile -t glint .     (push it where the cluster pulls from)
#   kubectl apply -f docs/ci/k8s-indexed-job.yaml      (the PVC glint-results must exist)
#   kubectl wait --for=condition=complete job/glint-golden-shards
#   kubectl create -f <(yq 'select(.metadata.name == "glint-golden-merge")' ...) or apply the
#   second document on its own; kubectl logs job/glint-golden-merge
# A shard pod exits 0 for any comparison outcome (0-4, kept in exit_code beside its report): the
# verdict is the merge's. It fails only on errors (64 and up): bad usage or input fail the whole
# Job at once (podFailurePolicy), a runtime error (70, 73) is retried.
# Checked by tests/ci_recipes_check.py (structure, and both commands run against a real build).
apiVersion: batch/v1
kind: Job
metadata:
  name: glint-golden-shards
spec:
  completions: 4
  parallelism: 4
  completionMode: Indexed
  backoffLimit: 4
  podFailurePolicy:
    rules:
      - action: FailJob
        onExitCodes:
          containerName: check
          operator: In
          values: [64, 65]
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: check
          image: glint:latest
          workingDir: /src/glint
          env:
            - name: GLINT_SHARD_COUNT
              value: "4"
            - name: CI
              value: "true"
          command:
            - sh
            - -c
            - |
              out=/results/shard-$JOB_COMPLETION_INDEX
              glint check tests/lecture_suite.json --shard env --out "$out"
              code=$?
              mkdir -p "$out" && echo "$code" > "$out/exit_code"
              [ "$code" -lt 64 ] || exit "$code"
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: glint-results
---
apiVersion: batch/v1
kind: Job
metadata:
  name: glint-golden-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: glint:latest
          workingDir: /src/glint
          env:
            - name: CI
              value: "true"
          command:
            - sh
            - -c
            - glint check --merge /results/shard-0 /results/shard-1 /results/shard-2 /results/shard-3 --out /results/report
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: glint-results
