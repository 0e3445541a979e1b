# A golden-image suite over a CI job matrix (GitHub Actions), with glint's own exit codes.
# Copy to .github/workflows/golden.yml. Each matrix job runs one shard; the merge job joins their
# folders into the report an unsharded run writes, and its exit code is the suite's verdict
# (0 pass, 1 warn, 2 fail, 3 mismatch, 4 missing golden; 64+ errors: docs/diff.md).
# Checked by tests/ci_recipes_check.py (YAML structure, and the shard and merge commands run
# against a real build).
name: golden images
on: [push, pull_request]

env:
  SHARDS: 4 # must equal the length of the matrix below

jobs:
  shard:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      fail-fast: false # every shard reports, so the merged report is whole
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - name: build (the README's setup script)
        run: scripts/setup.sh build
      - name: check one shard
        run: build/glint check tests/lecture_suite.json --shard ${{ matrix.shard }}/${{ env.SHARDS }} --out shard-${{ matrix.shard }}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: shard-${{ matrix.shard }}
          path: shard-${{ matrix.shard }}

  merge:
    needs: shard
    if: always()
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4 # the merge compares again with the goldens
      - name: build (the README's setup script)
        run: scripts/setup.sh build
      - uses: actions/download-artifact@v4
        with:
          pattern: shard-*
          path: shards
      - name: merge the shards
        run: build/glint check --merge shards/shard-* --out report
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: golden-report
          path: report
