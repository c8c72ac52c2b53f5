#!/usr/bin/env python3
"""The rule of agents/README.md ("Plan"): over the four validation conditions, a candidate that
loses no episode (AEL 1000 everywhere) ranks above one that does; then the higher mean AER.
Writes OUT/selection.csv (one row per candidate) and OUT/selected.txt.
Usage: select_student.py OUT NAME=MODEL [NAME=MODEL ...]"""
import csv
import json
import os
import sys

CONDITIONS = ["protocol", "combination", "blur4", "side_lit_camera_noise"]


def main():
    out, candidates = sys.argv[1], [c.split("=", 1) for c in sys.argv[2:]]
    rows = []
    for name, model in candidates:
        figures = {}
        for condition in CONDITIONS:
            overall = json.load(open(os.path.join(out, f"{name}_{condition}", "summary.json")))["overall"]
            figures[condition] = (overall["ael"], overall["aer"])
        loses = any(ael < 1000 for ael, _ in figures.values())
        mean_aer = sum(aer for _, aer in figures.values()) / len(figures)
        row = {"candidate": name, "model": model, "loses_an_episode": loses, "mean_aer": round(mean_aer, 2)}
        for condition, (ael, aer) in figures.items():
            row[f"{condition}_ael"], row[f"{condition}_aer"] = round(ael, 2), round(aer, 2)
        rows.append(row)
    rows.sort(key=lambda r: (r["loses_an_episode"], -r["mean_aer"]))
    with open(os.path.join(out, "selection.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    best = rows[0]
    with open(os.path.join(out, "selected.txt"), "w") as f:
        f.write(f"{best['candidate']} {best['model']}\n")
    for r in rows:
        print(f"{r['candidate']}: loses an episode {r['loses_an_episode']}, mean validation AER {r['mean_aer']}")
    print(f"selected: {best['candidate']} ({best['model']})")


if __name__ == "__main__":
    main()
