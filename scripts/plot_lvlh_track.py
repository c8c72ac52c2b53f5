#!/usr/bin/python3
"""Plots an `avt run` trajectory.csv of a `boresight: v_bar` orbit scene in the LVLH plane
(along-track y_L = z_I to the right, radial x_L = -y_I up) as an SVG, for docs/orbit.md.

    scripts/plot_lvlh_track.py out/run/trajectory.csv docs/results/orbit/ellipse_track.svg
"""
import csv
import sys

WIDTH, HEIGHT, MARGIN = 640, 360, 50


def main(csv_path, svg_path):
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    # LVLH coordinates under the V-bar boresight: y_L = z_I, x_L = -y_I.
    tracks = {
        "target": [(float(r["target_z_m"]), -float(r["target_y_m"])) for r in rows],
        "chaser": [(float(r["chaser_z_m"]), -float(r["chaser_y_m"])) for r in rows],
    }
    points = tracks["target"] + tracks["chaser"]
    y0, y1 = min(p[0] for p in points), max(p[0] for p in points)
    x0, x1 = min(p[1] for p in points), max(p[1] for p in points)
    # One scale for both axes, so the 2:1 ellipse looks 2:1.
    scale = min((WIDTH - 2 * MARGIN) / max(y1 - y0, 1e-9), (HEIGHT - 2 * MARGIN) / max(x1 - x0, 1e-9))

    def to_px(p):
        return MARGIN + (p[0] - y0) * scale, HEIGHT - MARGIN - (p[1] - x0) * scale

    colours = {"target": "#d62728", "chaser": "#1f77b4"}
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" font-family="sans-serif" '
           'font-size="12">', f'<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>']
    for name, track in tracks.items():
        step = max(1, len(track) // 2000)
        path = " ".join("%.1f,%.1f" % to_px(p) for p in track[::step])
        svg.append(f'<polyline fill="none" stroke="{colours[name]}" stroke-width="1.5" points="{path}"/>')
        sx, sy = to_px(track[0])
        svg.append(f'<circle cx="{sx:.1f}" cy="{sy:.1f}" r="4" fill="{colours[name]}"/>')
    svg.append(f'<text x="{MARGIN}" y="20">LVLH plane, {len(rows) - 1} steps: target (red) and chaser (blue); '
               f'dots at t = 0</text>')
    svg.append(f'<text x="{WIDTH - MARGIN}" y="{HEIGHT - 15}" text-anchor="end">along-track y_L '
               f'[{y0:.1f}, {y1:.1f}] m</text>')
    svg.append(f'<text x="15" y="{HEIGHT / 2}" transform="rotate(-90 15 {HEIGHT / 2})" text-anchor="middle">radial x_L '
               f'[{x0:.1f}, {x1:.1f}] m</text>')
    svg.append("</svg>")
    with open(svg_path, "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
