#!/usr/bin/python3
"""Plots a bench-reenact folder's figures over time: PSNR and SSIM against
the baseline's (reenact.json), landmark NME and identity distance
(faceapi.json, when scored). Writes DIR/figures.png.
Usage: tools/bench/reenact_plot.py DIR [DIR...]"""
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def plot(d):
    r = json.load(open(os.path.join(d, "reenact.json")))
    t = [f["time"] for f in r["frames"]]
    scored = os.path.join(d, "faceapi.json")
    fa = json.load(open(scored)) if os.path.exists(scored) else None
    rows = 4 if fa else 2
    fig, ax = plt.subplots(rows, 1, figsize=(9, 2.2 * rows), sharex=True)
    ax[0].plot(t, [f["psnr"] for f in r["frames"]], label="ours")
    ax[0].plot(t, [f["baseline_psnr"] for f in r["frames"]], label="2-D baseline", alpha=0.7)
    ax[0].set_ylabel("PSNR (dB)")
    ax[0].legend(loc="lower right")
    ax[1].plot(t, [f["ssim"] for f in r["frames"]], label="ours")
    ax[1].plot(t, [f["baseline_ssim"] for f in r["frames"]], label="2-D baseline", alpha=0.7)
    ax[1].set_ylabel("SSIM")
    if fa:
        fps = r["frames"][1]["frame"] / r["frames"][1]["time"] if len(r["frames"]) > 1 and r["frames"][1]["time"] else 25
        ft = [f["frame"] / fps for f in fa["frames"]]
        ax[2].plot(ft, [100 * f["nme"] if f["nme"] is not None else float("nan") for f in fa["frames"]])
        ax[2].set_ylabel("NME (%)")
        ax[3].plot(ft, [f["identity"] for f in fa["frames"]])
        ax[3].set_ylabel("identity distance")
    ax[-1].set_xlabel("seconds")
    fig.suptitle(f"{os.path.basename(r['video'])}: head from frame {r['frame_k']}")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "figures.png"), dpi=80)


for d in sys.argv[1:]:
    plot(d)
