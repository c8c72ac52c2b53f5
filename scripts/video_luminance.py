#!/usr/bin/python3
"""The mean grey level of each frame of an `avt run` video.mp4 as a CSV (time_s, luminance in
[0, 255]), an SVG plot of it and a strip of frames (PNG), for docs/results/orbit_lighting/.

    scripts/video_luminance.py out/eclipse/video.mp4 --period 0.1 --every 10 --crop 384:320:0:32 \\
        --csv docs/results/orbit_lighting/luminance.csv --svg docs/results/orbit_lighting/luminance.svg \\
        --strip docs/results/orbit_lighting/strip.png --strip-times 0,30,34,38,42,2160,2180,2200

Frames are read through ffmpeg as 8-bit grey (BT.601 luma); `--crop w:h:x:y` keeps a
rectangle (the chaser camera's panel, without its caption: `--crop 384:320:0:32` for a 256 px
camera's video); `--every k` keeps one frame in k.
"""
import argparse
import json
import subprocess

import numpy as np

WIDTH, HEIGHT, MARGIN = 640, 300, 50


def frame_size(video, crop):
    if crop:
        width, height = crop.split(":")[:2]
        return int(width), int(height)
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                            "stream=width,height", "-of", "json", video], check=True, capture_output=True, text=True)
    stream = json.loads(probe.stdout)["streams"][0]
    return stream["width"], stream["height"]


def crop_filter(crop):
    return ["crop=" + crop] if crop else []


def luminances(video, crop):
    width, height = frame_size(video, crop)
    filters = crop_filter(crop)
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", video] + (["-vf", ",".join(filters)] if filters else []) +
                         ["-f", "rawvideo", "-pix_fmt", "gray", "-"], check=True, capture_output=True).stdout
    frames = np.frombuffer(raw, dtype=np.uint8).reshape(-1, height, width)
    return frames.reshape(len(frames), -1).mean(axis=1)


def write_svg(path, times, values):
    t0, t1 = times[0], times[-1]
    v1 = max(values.max(), 1e-9)

    def px(t, v):
        return MARGIN + (t - t0) / max(t1 - t0, 1e-9) * (WIDTH - 2 * MARGIN), HEIGHT - MARGIN - v / v1 * (HEIGHT - 2 * MARGIN)

    points = " ".join("%.1f,%.1f" % px(t, v) for t, v in zip(times, values))
    with open(path, "w") as f:
        f.write('<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
                'font-size="12">\n' % (WIDTH, HEIGHT))
        f.write('<rect width="100%" height="100%" fill="white"/>\n')
        f.write('<polyline fill="none" stroke="#d62728" stroke-width="1.5" points="%s"/>\n' % points)
        f.write('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>\n'
                % (MARGIN, HEIGHT - MARGIN, WIDTH - MARGIN, HEIGHT - MARGIN))
        f.write('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>\n' % (MARGIN, MARGIN, MARGIN, HEIGHT - MARGIN))
        f.write('<text x="%d" y="%d" text-anchor="middle">episode time (s), 0 .. %.0f</text>\n'
                % (WIDTH / 2, HEIGHT - 15, t1))
        f.write('<text x="15" y="%d" transform="rotate(-90 15 %d)" text-anchor="middle">mean grey level, 0 .. %.1f'
                '</text>\n' % (HEIGHT / 2, HEIGHT / 2, v1))
        f.write("</svg>\n")


def write_strip(video, path, times, period, crop):
    # One frame at each time, side by side, scaled to 128 px wide.
    selects = "+".join("eq(n\\,%d)" % round(t / period) for t in times)
    filters = ["select='%s'" % selects] + crop_filter(crop) + ["scale=128:-1", "tile=%dx1" % len(times)]
    subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", video, "-vf", ",".join(filters), "-frames:v", "1", path],
                   check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("video")
    parser.add_argument("--period", type=float, required=True, help="s between frames (episode.control_period_s)")
    parser.add_argument("--every", type=int, default=1)
    parser.add_argument("--crop", default="", help="w:h:x:y, the rectangle to measure (ffmpeg's crop)")
    parser.add_argument("--csv", required=True)
    parser.add_argument("--svg")
    parser.add_argument("--strip")
    parser.add_argument("--strip-times", default="")
    args = parser.parse_args()
    values = luminances(args.video, args.crop)
    times = np.arange(len(values)) * args.period
    keep = slice(None, None, args.every)
    with open(args.csv, "w") as f:
        f.write("time_s,luminance\n")
        for t, v in zip(times[keep], values[keep]):
            f.write("%.1f,%.2f\n" % (t, v))
    if args.svg:
        write_svg(args.svg, times[keep], values[keep])
    if args.strip:
        write_strip(args.video, args.strip, [float(t) for t in args.strip_times.split(",")], args.period, args.crop)


if __name__ == "__main__":
    main()
