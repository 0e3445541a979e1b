#!/usr/bin/env python3
"""Per-object --quality auto against the uniform configurations, as docs/auto-quality.md reports.

For each scene at 512x512 and each tolerance E (1/255 and 2/255, image scope):
  - `glint render --quality auto --tolerance E --error --json`: the per-object choice, its
    predicted error, its full-size image-scope error against the full ground truth (--error),
    and the time spent choosing;
  - `glint render --quality auto --tolerance E --benchmark 15`: the chosen frame's median time;
  - `glint sweep` over the uniform grid: the cheapest uniform configuration (by measured frame
    time) whose measured image-scope error meets E.
Writes table.md, results.json and predicted_vs_measured.svg into the output folder.

usage: scripts/auto_quality_table.py BUILD_DIR OUT_DIR [--chart-only]
"""
import csv, json, os, subprocess, sys, tempfile

SCENES = ["scenes/showcase.json", "scenes/lecture/specular_highlight.json", "scenes/lecture/tube_light.json",
          "scenes/lecture/spotlight_stage.json", "scenes/lecture/gouraud_missed_highlight.json",
          "scenes/lecture/mach_bands.json", "scenes/lecture/positional_light.json",
          "scenes/lecture/cube_averaged_normals.json"]
TOLERANCES = [1.0, 2.0]
SIZE = "512x512"


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}): {p.stderr}")
    return p.stdout


def main():
    build, out = sys.argv[1], sys.argv[2]
    glint = os.path.join(build, "glint")
    os.makedirs(out, exist_ok=True)
    results = []
    if "--chart-only" in sys.argv:  # redraw from the last run's results.json
        results = json.load(open(os.path.join(out, "results.json")))
    for scene in [] if results else SCENES:
        with tempfile.TemporaryDirectory() as tmp:
            run([glint, "sweep", scene, "--size", SIZE, "--levels", "4,8,16,32,64,128", "--samples", "1,2,4,8,16,32,64",
                 "--frames", "9", "-q", "-o", tmp])
            with open(os.path.join(tmp, "sweep.csv")) as f:
                grid = list(csv.DictReader(f))
            for e in TOLERANCES:
                png = os.path.join(tmp, "auto.png")
                j = json.loads(run([glint, "render", scene, "--size", SIZE, "--quality", "auto", "--tolerance", str(e),
                                    "--error", "--json", "-o", png]))
                bench = json.loads(run([glint, "render", scene, "--size", SIZE, "--quality", "auto", "--tolerance",
                                        str(e), "--benchmark", "15", "-q", "-o", png]))
                ok = [r for r in grid if float(r["image_error_255"]) <= e]
                uniform = min(ok, key=lambda r: float(r["median_ms"])) if ok else None
                q = j["quality"]
                results.append({
                    "scene": scene, "tolerance": e, "met": q["met"], "msaa": q["msaa"],
                    "objects": [f'{o["shading"]}' + (f' L{o["level"]}' if o["level"] else "") for o in q["objects"]],
                    "lights": [o["samples"] for o in q.get("lights", [])],
                    "predicted": q["predicted"], "measured": j["error"]["image_mean"],
                    "measured_interior": j["error"]["mean"], "choose_ms": q["choose_ms"],
                    "frame_ms": bench["median_ms"], "work": q["work"], "uniform_work_predicted": q["uniform_work"],
                    "uniform": None if not uniform else {
                        "config": f'{uniform["shading"]} L{uniform["level"]}' +
                                  (f' s{uniform["area_samples"]}' if uniform["area_samples"] != "0" else ""),
                        "frame_ms": float(uniform["median_ms"]), "error": float(uniform["image_error_255"])},
                    "start_to_png_ms": sum(j["ms"].values()),
                })
                print(json.dumps(results[-1]), flush=True)
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    lines = ["| scene | E | per-object choice (area samples, msaa) | predicted | measured | frame ms | cheapest uniform meeting E (measured) | its frame ms | time ratio | choosing ms | start-to-PNG ms |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        u = r["uniform"]
        choice = ", ".join(r["objects"]) + (f'; samples {r["lights"]}' if r["lights"] else "") + f'; msaa {r["msaa"]}'
        lines.append(f'| {os.path.basename(r["scene"])} | {r["tolerance"]:g} | {choice} | {r["predicted"]:.3f} | '
                     f'{r["measured"]:.3f} | {r["frame_ms"]:.2f} | {u["config"] if u else "none"} | '
                     f'{u["frame_ms"] if u else float("nan"):.2f} | '
                     f'{(r["frame_ms"] / u["frame_ms"]) if u else float("nan"):.2f} | {r["choose_ms"]:.0f} | '
                     f'{r["start_to_png_ms"]:.0f} |')
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    # Predicted against measured, log-log, with the factor-2 band.
    import math
    W, H, M = 420, 420, 50
    pts = [(r["measured"], r["predicted"]) for r in results if r["measured"] > 0 and r["predicted"] > 0]
    lo = min(min(p) for p in pts) / 1.5
    hi = max(max(p) for p in pts) * 1.5
    def sx(v): return M + (math.log10(v) - math.log10(lo)) / (math.log10(hi) - math.log10(lo)) * (W - 2 * M)
    def sy(v): return H - M - (math.log10(v) - math.log10(lo)) / (math.log10(hi) - math.log10(lo)) * (H - 2 * M)
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="11">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W/2}" y="18" text-anchor="middle" font-size="13">predicted vs measured image error (1/255), 512x512</text>']
    for f_, dash in ((1, ""), (2, ' stroke-dasharray="4 3"'), (0.5, ' stroke-dasharray="4 3"')):
        x0, x1 = max(lo, lo / f_), min(hi, hi / f_)  # the line predicted = f * measured, inside the plot
        svg.append(f'<line x1="{sx(x0)}" y1="{sy(f_ * x0)}" x2="{sx(x1)}" y2="{sy(f_ * x1)}" stroke="#888"{dash}/>')
    for m_, p_ in pts:
        svg.append(f'<circle cx="{sx(m_):.1f}" cy="{sy(p_):.1f}" r="4" fill="#c33"/>')
    for v in (0.1, 0.2, 0.5, 1, 2, 5):
        if lo < v < hi:
            svg.append(f'<text x="{sx(v)}" y="{H - M + 16}" text-anchor="middle">{v:g}</text>')
            svg.append(f'<text x="{M - 6}" y="{sy(v) + 4}" text-anchor="end">{v:g}</text>')
    svg.append(f'<text x="{W/2}" y="{H - 10}" text-anchor="middle">measured (full image vs full truth)</text>')
    svg.append(f'<text x="14" y="{H/2}" transform="rotate(-90 14 {H/2})" text-anchor="middle">predicted</text>')
    svg.append("</svg>")
    with open(os.path.join(out, "predicted_vs_measured.svg"), "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
