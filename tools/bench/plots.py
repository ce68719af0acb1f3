#!/usr/bin/python3
"""docs/results.md's charts, from the benchmarks' own JSON (matplotlib, Debian's python3-matplotlib).

  frame_rate.png   frame rate against the frame's size, per mode, per LP_NUM_THREADS (bench.json files)
  bake_time.png    bake time against the map's size, per view count (bench.json)
  alignment.png    word and phoneme timing error of the lip sync, per voice (align.json)
  realism.png      PSNR of novel views against the angle, per condition (realism.json)

Usage: plots.py [--bench DIR_OR_JSON ...] [--align align.json] [--realism realism.json] -o OUT_DIR
Each chart is written when its input is given; the title names the device the JSON names."""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path, name):
    if os.path.isdir(path):
        path = os.path.join(path, name)
    with open(path, encoding="utf-8") as f:
        return json.load(f), path


def save(fig, out, name):
    fig.tight_layout()
    path = os.path.join(out, name)
    fig.savefig(path + ".tmp.png", dpi=100)
    os.replace(path + ".tmp.png", path)
    plt.close(fig)
    print("wrote", path)


def device_line(j):
    e = j.get("environment", j)
    return f"{e.get('device', '?')}, {e.get('driver', '')}, {e.get('cpu_count', '?')} CPUs"


def threads_of(j):
    return str(j.get("environment", j).get("lp_num_threads", "default"))


SHOWN = ("textured/cached/full", "textured/standard/full", "textured/cached/face", "smooth/full")


def frame_rate(benches, out):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    colours = {m: f"C{i}" for i, m in enumerate(SHOWN)}
    for j in benches:
        threads = threads_of(j)
        modes = {}
        for c in j.get("frames", []):
            modes.setdefault(c["mode"], []).append((c["width"] * c["height"] / 1e6, c["fps"], f"{c['width']}x{c['height']}"))
        for mode, cells in sorted(modes.items()):
            # Every mode at the default threads; the full scene alone at the others (a readable chart).
            if mode not in SHOWN or (threads not in ("default", "2") and mode != "textured/cached/full"):
                continue
            cells.sort()
            ax.plot([c[0] for c in cells], [c[1] for c in cells], marker="o", color=colours[mode],
                    linestyle="-" if threads in ("default", "2") else "--",
                    label=f"{mode}, LP_NUM_THREADS={threads}")
    if not ax.lines:
        return False
    ax.set_xlabel("frame size (megapixels)")
    ax.set_ylabel("frames per second (median)")
    ax.set_ylim(bottom=0)
    ax.axhline(28, color="grey", linewidth=0.8, linestyle=":")
    ax.text(ax.get_xlim()[1], 28, " thesis, Riva TNT best (28)", va="bottom", ha="right", fontsize=7, color="grey")
    ax.set_title("The demo head's frame rate, headless\n" + device_line(benches[0]), fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    save(fig, out, "frame_rate.png")
    return True


def bake_time(benches, out):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for j in [b for b in benches if b.get("bake")][:1]:
        views = {}
        for c in j.get("bake", []):
            views.setdefault(c["views"], []).append((c["map_size"], c["gpu_bake_ms"], c["total_ms"]))
        for v, cells in sorted(views.items()):
            cells.sort()
            ax.plot([c[0] for c in cells], [c[1] for c in cells], marker="o", label=f"gpu_bake stage (with the fill on the CPU), {v} view(s)")
            ax.plot([c[0] for c in cells], [c[2] for c in cells], marker="s", linestyle="--", alpha=0.6,
                    label=f"the whole bake, {v} view(s)")
    if not ax.lines:
        return False
    ax.set_xscale("log", base=2)
    ax.set_xlabel("face map size (texels a side)")
    ax.set_ylabel("milliseconds")
    ax.set_title("Bake time against the map's size\n" + device_line(benches[0]), fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    save(fig, out, "bake_time.png")
    return True


def alignment(j, out):
    voices = j.get("voices", [])
    if not voices:
        return False
    fig, ax = plt.subplots(figsize=(7, 4.2))
    names = [v["voice"] for v in voices]
    xs = range(len(names))
    ax.bar([x - 0.2 for x in xs], [1000 * v["word_median_s"] for v in voices], width=0.4, label="word onsets")
    phonemes = [1000 * v["phoneme_median_s"] if v.get("phonemes") else float("nan") for v in voices]
    ax.bar([x + 0.2 for x in xs], phonemes, width=0.4, label="phoneme onsets")
    for x, p in zip(xs, phonemes):
        if p != p:  # a voice whose synthesizer gives no phoneme times to measure against
            ax.text(x + 0.2, 0.5, "n/a", ha="center", fontsize=7)
    ax.set_xticks(list(xs))
    ax.set_xticklabels(names, rotation=30, ha="right", fontsize=7)
    ax.set_ylabel("median timing error (ms)")
    ax.set_title("Lip sync to a recording: forced alignment's error against the synthesizer's own timing", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, axis="y")
    save(fig, out, "alignment.png")
    return True


def realism(j, out):
    conditions = j.get("conditions", [])
    if not conditions:
        return False
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for c in conditions:
        views = sorted((v["yaw"], v["psnr_db"]) for v in c["views"] if abs(v["pitch"]) < 1e-6)
        ax.plot([v[0] for v in views], [v[1] for v in views], marker="o", label=c["condition"])
    ax.set_xlabel("yaw of the novel view (degrees)")
    ax.set_ylabel("PSNR against the truth (dB)")
    ax.set_title("A synthetic person photographed, rebuilt and seen from new angles (bench-real)", fontsize=9)
    ax.legend(fontsize=6, ncol=2)
    ax.grid(alpha=0.3)
    save(fig, out, "realism.png")
    return True


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bench", nargs="*", default=[], help="bench output folders or bench.json files")
    p.add_argument("--align", help="align.json (bench --align)")
    p.add_argument("--realism", help="realism.json (bench-real)")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    made = 0
    benches = [load(b, "bench.json")[0] for b in a.bench]
    if benches:
        made += frame_rate(benches, a.output)
        made += bake_time(benches, a.output)
    if a.align:
        made += alignment(load(a.align, "align.json")[0], a.output)
    if a.realism:
        made += realism(load(a.realism, "realism.json")[0], a.output)
    if not made:
        sys.exit("plots.py: no chart: the JSON given holds no cells")


if __name__ == "__main__":
    main()
