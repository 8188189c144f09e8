#!/usr/bin/env python3
"""Landmark accuracy of `head_features auto` on the annotated heads, with the face shape model
built from all heads and with it built from all heads but the one scored (leave one head out).

    tools/evaluate_landmarks.py BUILD/src/head_features OUTDIR [--data ../shared/data]
                                [--samples .samples] [-- EXTRA auto FLAGS]

Writes OUTDIR/summary.json and prints, per head and pooled, the median error in % IOD and the
share under 5 / 10 % IOD (a missing landmark counts as a miss), as ../shared/tools/score_landmarks.py
computes them.
"""
import argparse, json, os, statistics, subprocess, sys

HEADS = {"WaltHead": "WaltHead.obj", "mannequin-devil": None, "sfm_reference": "sfm_reference.obj",
         "nefertiti": "nefertiti.obj", "LeePerrySmith": "LeePerrySmith.obj"}


def errors(gt_path, pred_path):
    gt = json.load(open(gt_path))
    pred = {l["name"]: l["position"] for l in json.load(open(pred_path))["landmarks"]} if pred_path else {}
    p = {l["name"]: l["position"] for l in gt["landmarks"]}
    iod = sum((a - b) ** 2 for a, b in zip(p["right_eye_outer"], p["left_eye_outer"])) ** 0.5
    out = {}
    for l in gt["landmarks"]:
        q = pred.get(l["name"])
        out[l["name"]] = float("inf") if q is None else 100 * sum((a - b) ** 2 for a, b in zip(q, l["position"])) ** 0.5 / iod
    return out


def summary(errs):
    v = sorted(errs)
    return {"median": statistics.median(v) if v else float("nan"), "under5": sum(e < 5 for e in v) / len(v),
            "under10": sum(e < 10 for e in v) / len(v), "n": len(v)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli"); ap.add_argument("out")
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--data", default=os.path.join(here, "..", "..", "shared", "data"))
    ap.add_argument("--samples", default=os.path.join(here, "..", ".samples"))
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    result = {}
    for mode in ("all_heads", "leave_one_out"):
        pooled = []
        for head, mesh in HEADS.items():
            mesh_path = os.path.join(a.samples, "mannequin-devil.off") if mesh is None else os.path.join(a.data, mesh)
            gt = os.path.join(a.data, head + ".landmarks.json")
            if not os.path.exists(mesh_path) or not os.path.exists(gt):
                print("skipped", head, "(no mesh or ground truth)"); continue
            out = os.path.join(a.out, mode, head)
            flags = list(a.extra)
            if mode == "leave_one_out" and "--face-model" not in flags:
                others = [os.path.join(a.data, h + ".landmarks.json") for h in HEADS if h != head]
                model = os.path.join(a.out, mode, "model_without_" + head + ".json")
                os.makedirs(os.path.dirname(model), exist_ok=True)
                subprocess.run([a.cli, "face-model", *others, "-o", model], check=True)
                flags += ["--face-model", model]
            run = subprocess.run([a.cli, "auto", mesh_path, "-o", out, "--quiet", *flags], capture_output=True, text=True)
            pred = os.path.join(out, "landmarks.json") if run.returncode == 0 else None
            e = errors(gt, pred)
            pooled += list(e.values())
            s = summary(list(e.values()))
            s["exit"] = run.returncode
            s["errors"] = e
            result.setdefault(mode, {})[head] = s
            print("%-14s %-16s exit %d  median %6.2f %%  <5 %%: %3.0f %%  <10 %%: %3.0f %%" % (
                mode, head, run.returncode, s["median"], 100 * s["under5"], 100 * s["under10"]), flush=True)
        s = summary(pooled)
        result.setdefault(mode, {})["pooled"] = s
        print("%-14s %-16s         median %6.2f %%  <5 %%: %3.0f %%  <10 %%: %3.0f %%" % (
            mode, "POOLED", s["median"], 100 * s["under5"], 100 * s["under10"]))
    json.dump(result, open(os.path.join(a.out, "summary.json"), "w"), indent=1, default=str)


if __name__ == "__main__":
    main()
