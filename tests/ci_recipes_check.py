#!/usr/bin/env python3
"""Checks docs/ci/'s recipes as far as a machine without a CI service, a cluster or Slurm allows
(run by tests/ci_recipes_test.cpp):

- github-actions.yml: YAML structure (matrix 1..SHARDS, fail-fast off, the merge job needs the
  shards and always runs); then every shard's `run:` step and the merge step, as written, with
  the matrix values substituted, in a scratch checkout.
- k8s-indexed-job.yaml: two Jobs; the first Indexed with completions == parallelism ==
  GLINT_SHARD_COUNT and a podFailurePolicy naming its container; its command run once per
  index with JOB_COMPLETION_INDEX set, then the merge Job's command, with /results mapped to a
  scratch folder (what the volume mount does).
- Dockerfile: FROM debian:12, every RUN line is the README's scripts/setup.sh and nothing else,
  the WORKDIR and PATH are the ones the Job uses, and setup.sh's packages are Debian packages
  known to dpkg here (this is Debian 12).
- slurm-array.sh: bash -n, shellcheck, every array task run with the SLURM_* variables Slurm
  sets, then the merge command its header gives.

All three merged reports must be the unsharded report (timings aside) and pass.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

import yaml

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL: " + what)
    return cond


def sh(cmd, cwd, env=None, shell="sh"):
    r = subprocess.run([shell, "-c", cmd], cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return r.returncode, r.stdout


def without_seconds(j):
    if isinstance(j, dict):
        return {k: without_seconds(v) for k, v in j.items() if k != "seconds"}
    if isinstance(j, list):
        return [without_seconds(v) for v in j]
    return j


def scratch_checkout(work, source, glint, name):
    """A folder that looks like a checkout with a build: tests/ and scenes/ from the source,
    build/glint the binary under test."""
    root = os.path.join(work, name)
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(os.path.join(root, "build"))
    for d in ("tests", "scenes"):
        os.symlink(os.path.join(source, d), os.path.join(root, d))
    os.symlink(glint, os.path.join(root, "build", "glint"))
    return root


def report_of(folder):
    with open(os.path.join(folder, "report.json")) as f:
        return json.load(f)


def github(source, glint, work, reference):
    with open(os.path.join(source, "docs/ci/github-actions.yml")) as f:
        wf = yaml.safe_load(f)
    jobs = wf.get("jobs", {})
    shards = int(wf["env"]["SHARDS"])
    shard, merge = jobs.get("shard", {}), jobs.get("merge", {})
    matrix = shard.get("strategy", {}).get("matrix", {}).get("shard")
    check(matrix == list(range(1, shards + 1)), f"github: matrix.shard {matrix} is not 1..{shards}")
    check(shard.get("strategy", {}).get("fail-fast") is False, "github: fail-fast must be off")
    check(merge.get("needs") == "shard" and "always()" in str(merge.get("if")), "github: merge must need shard and always run")
    check(shard.get("container") == "debian:12", "github: shards must run in debian:12")
    root = scratch_checkout(work, source, glint, "github")
    runs = [s["run"] for s in shard.get("steps", []) if "run" in s]
    check(runs and runs[0] == "scripts/setup.sh build", "github: the shard job must build with scripts/setup.sh build")
    env = dict(os.environ, CI="true")
    for k in matrix or []:
        for cmd in runs[1:]:
            cmd = cmd.replace("${{ matrix.shard }}", str(k)).replace("${{ env.SHARDS }}", str(shards))
            check("${{" not in cmd, "github: unsubstituted expression in " + cmd)
            code, out = sh(cmd, root, env)
            check(code == 0, f"github: shard {k}: `{cmd}` exited {code}\n{out}")
        # upload-artifact name shard-K, download-artifact path shards/ -> shards/shard-K
        os.makedirs(os.path.join(root, "shards"), exist_ok=True)
        os.rename(os.path.join(root, f"shard-{k}"), os.path.join(root, "shards", f"shard-{k}"))
    merge_runs = [s["run"] for s in merge.get("steps", []) if "run" in s]
    for cmd in merge_runs[1:]:
        code, out = sh(cmd, root, env)
        check(code == 0, f"github: merge `{cmd}` exited {code}\n{out}")
    check(without_seconds(report_of(os.path.join(root, "report"))) == reference, "github: merged report differs")


def kubernetes(source, glint, work, reference):
    with open(os.path.join(source, "docs/ci/k8s-indexed-job.yaml")) as f:
        docs = list(yaml.safe_load_all(f))
    check(len(docs) == 2, "k8s: expected two Jobs (shards, merge)")
    shards_job, merge_job = docs[0], docs[1]
    for d in docs:
        check(d.get("apiVersion") == "batch/v1" and d.get("kind") == "Job", "k8s: not a batch/v1 Job")
    spec = shards_job["spec"]
    pod = spec["template"]["spec"]
    container = pod["containers"][0]
    env = {e["name"]: e["value"] for e in container.get("env", [])}
    n = int(env.get("GLINT_SHARD_COUNT", "0"))
    check(spec.get("completionMode") == "Indexed", "k8s: completionMode must be Indexed")
    check(spec.get("completions") == n and spec.get("parallelism") == n,
          f"k8s: completions {spec.get('completions')} and parallelism {spec.get('parallelism')} must equal GLINT_SHARD_COUNT {n}")
    check(pod.get("restartPolicy") == "Never", "k8s: podFailurePolicy needs restartPolicy Never")
    rules = spec.get("podFailurePolicy", {}).get("rules", [])
    check(any(r.get("onExitCodes", {}).get("containerName") == container["name"] and 64 in r["onExitCodes"]["values"]
              for r in rules), "k8s: podFailurePolicy must fail the Job on usage errors of the check container")
    mount = container["volumeMounts"][0]["mountPath"]
    check(container["command"][:2] == ["sh", "-c"], "k8s: command must be sh -c")
    with open(os.path.join(source, "docs/ci/Dockerfile")) as f:
        dockerfile = f.read()
    workdir = re.search(r"^WORKDIR (\S+)", dockerfile, re.M).group(1)
    check(container.get("workingDir") == workdir, "k8s: workingDir must be the image's WORKDIR")
    root = scratch_checkout(work, source, glint, "k8s")
    results = os.path.join(work, "k8s-results")
    shutil.rmtree(results, ignore_errors=True)
    os.makedirs(results)
    run_env = dict(os.environ, PATH=os.path.join(root, "build") + os.pathsep + os.environ["PATH"], **env)
    script = container["command"][2].replace(mount, results)
    for i in range(n):
        code, out = sh(script, root, dict(run_env, JOB_COMPLETION_INDEX=str(i)))
        check(code == 0, f"k8s: index {i} exited {code}\n{out}")
        with open(os.path.join(results, f"shard-{i}", "exit_code")) as f:
            check(f.read().strip() == "0", f"k8s: index {i} recorded a non-zero outcome")
    merge_container = merge_job["spec"]["template"]["spec"]["containers"][0]
    merge_cmd = merge_container["command"][2]
    check(all(f"{mount}/shard-{i}" in merge_cmd for i in range(n)), "k8s: the merge must list every shard folder")
    code, out = sh(merge_cmd.replace(mount, results), root, run_env)
    check(code == 0, f"k8s: merge exited {code}\n{out}")
    check(without_seconds(report_of(os.path.join(results, "report"))) == reference, "k8s: merged report differs")


def docker(source):
    with open(os.path.join(source, "docs/ci/Dockerfile")) as f:
        lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    check(lines[0] == "FROM debian:12", "docker: the image must be FROM debian:12")
    runs = [l[4:] for l in lines if l.startswith("RUN ")]
    check(runs == ["scripts/setup.sh build"], f"docker: RUN lines must be the setup script alone, got {runs}")
    check(lines.index("COPY . .") < lines.index("RUN scripts/setup.sh build"), "docker: COPY must come before RUN")
    check(any(l.startswith("ENV PATH=/src/glint/build:") for l in lines), "docker: PATH must hold setup.sh's build/")
    with open(os.path.join(source, "scripts/setup.sh")) as f:
        setup = f.read()
    packages = re.search(r"packages=\((.*?)\)", setup, re.S).group(1).split()
    check(len(packages) > 10, "docker: cannot read setup.sh's package list")
    missing = [p for p in packages if subprocess.run(["dpkg-query", "-W", p], stdout=subprocess.DEVNULL,
                                                     stderr=subprocess.DEVNULL).returncode != 0]
    check(not missing, f"docker: setup.sh names packages dpkg does not know here: {missing}")
    with open("/etc/os-release") as f:
        check('VERSION_ID="12"' in f.read(), "docker: this check must run on Debian 12 to vouch for the packages")


def slurm(source, glint, work, reference):
    script = os.path.join(source, "docs/ci/slurm-array.sh")
    code, out = sh(f"bash -n '{script}'", source)
    check(code == 0, "slurm: bash -n: " + out)
    check(shutil.which("shellcheck") is not None, "slurm: shellcheck is not installed (apt-get install shellcheck)")
    code, out = sh(f"shellcheck '{script}'", source)
    check(code == 0, "slurm: shellcheck:\n" + out)
    with open(script) as f:
        text = f.read()
    lo, hi = map(int, re.search(r"^#SBATCH --array=(\d+)-(\d+)$", text, re.M).groups())
    wrap = re.search(r"--wrap '([^']*)'", text).group(1)
    root = scratch_checkout(work, source, glint, "slurm")
    env = dict(os.environ, CI="true", SLURM_SUBMIT_DIR=root, SLURM_ARRAY_TASK_MIN=str(lo), SLURM_ARRAY_TASK_MAX=str(hi),
               SLURM_ARRAY_TASK_COUNT=str(hi - lo + 1))
    env.pop("JOB_COMPLETION_INDEX", None)
    for task in range(lo, hi + 1):
        code, out = sh(f"'{script}'", work, dict(env, SLURM_ARRAY_TASK_ID=str(task)), shell="bash")
        check(code == 0, f"slurm: task {task} exited {code}\n{out}")
    code, out = sh(wrap, root, env)
    check(code == 0, f"slurm: merge `{wrap}` exited {code}\n{out}")
    check(without_seconds(report_of(os.path.join(root, "results", "report"))) == reference, "slurm: merged report differs")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--glint", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    root = scratch_checkout(a.work, a.source, a.glint, "unsharded")
    code, out = sh("build/glint check tests/lecture_suite.json -q --out whole", root)
    if not check(code == 0, f"the unsharded suite exited {code}\n{out}"):
        return 1
    reference = without_seconds(report_of(os.path.join(root, "whole")))
    docker(a.source)
    github(a.source, a.glint, a.work, reference)
    kubernetes(a.source, a.glint, a.work, reference)
    slurm(a.source, a.glint, a.work, reference)
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
