"""Runs vboxplot on a small run written by DatSampleWriter and checks its files and exit codes."""
import math
import os
import shutil
import subprocess
import sys
import tempfile


def check(cond, what):
    if not cond:
        print("FAIL:", what)
        sys.exit(1)


def gif_frames(data):
    """Counts the images of a GIF by walking its blocks (GIF89a spec)."""
    check(data[:6] == b"GIF89a", "GIF89a header")
    flags = data[10]
    pos = 13 + (3 * (2 << (flags & 7)) if flags & 0x80 else 0)
    frames = 0
    while True:
        kind = data[pos]
        if kind == 0x3B:
            return frames
        if kind == 0x21:
            pos += 2
        elif kind == 0x2C:
            frames += 1
            local = data[pos + 9]
            pos += 10 + (3 * (2 << (local & 7)) if local & 0x80 else 0) + 1
        else:
            check(False, "unknown GIF block 0x%02x at %d" % (kind, pos))
        while data[pos] != 0:
            pos += data[pos] + 1
        pos += 1


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    check(head[:8] == b"\x89PNG\r\n\x1a\n", "PNG signature of " + path)
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def run(args):
    return subprocess.run(args, capture_output=True, text=True)


def main():
    writer, vboxplot = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "data")
        subprocess.run([writer, data], check=True)

        r = run([vboxplot, "--dir=" + data, "--format=png", "--dpi=100", "--xmax=10000", "--ymax=3000",
                 "--major_locator=2000", "--minor_locator=500", "--gif", os.path.join(data, "process.gif"),
                 "--delay=50", "--max_workers=2"])
        check(r.returncode == 0, "vboxplot exit 0: " + r.stderr)
        check("3 of 3 pictures" in r.stdout, r.stdout)
        pngs = sorted(f for f in os.listdir(data) if f.endswith(".png"))
        check(pngs == ["all_0000000000.png", "all_0000002000.png", "all_0000004000.png"], str(pngs))
        w, h = png_size(os.path.join(data, pngs[0]))
        check(w == math.ceil(14 / 2.54 * 100), "width from --pagesize 14 cm at 100 dpi: %d" % w)
        check(h < w, "a wide picture for a wide model")
        for p in pngs[1:]:
            check(png_size(os.path.join(data, p)) == (w, h), "one window for the whole run")
        with open(os.path.join(data, "process.gif"), "rb") as f:
            gif = f.read()
        check(gif_frames(gif) == 3, "three animation frames")
        check(b"NETSCAPE2.0" in gif, "looping animation")

        # Same input, same pictures.
        first = open(os.path.join(data, pngs[2]), "rb").read()
        r = run([vboxplot, "--dir=" + data, "--format=png", "--dpi=100", "--xmax=10000", "--ymax=3000",
                 "--major_locator=2000", "--minor_locator=500", "-q"])
        check(r.returncode == 0 and r.stdout == "", "quiet run")
        check(open(os.path.join(data, pngs[2]), "rb").read() == first, "reproducible PNG")

        # Every vector format and JPEG.
        for fmt, magic in (("ps", b"%!PS-Adobe"), ("pdf", b"%PDF-"), ("svg", b"<?xml"), ("jpg", b"\xff\xd8\xff")):
            out = os.path.join(tmp, fmt)
            r = run([vboxplot, "--dir=" + data, "--format=" + fmt, "--dpi=50", "--out=" + out, "--bondplot",
                     "--topshow=false", "--rightshow=false", "-q"])
            check(r.returncode == 0, fmt + ": " + r.stderr)
            files = sorted(os.listdir(out))
            check(len(files) == 3 and files[0].endswith("." + fmt), str(files))
            check(open(os.path.join(out, files[0]), "rb").read()[:len(magic)] == magic, fmt + " signature")

        # A colormap found in --dir by its bare name.
        with open(os.path.join(data, "MyColorMap.txt"), "w") as f:
            f.write("0 0 1\n" * 10)
        r = run([vboxplot, "--dir=" + data, "--format=png", "--dpi=30", "--colormap=MyColorMap.txt", "-q",
                 "--out=" + os.path.join(tmp, "cm")])
        check(r.returncode == 0, "colormap from --dir: " + r.stderr)

        # Exit codes: 2 usage, 4 I/O, with the reason.
        r = run([vboxplot, "--dir=" + data, "--format=bmp"])
        check(r.returncode == 2 and "unknown --format 'bmp'" in r.stderr, "bad format: %d %s" % (r.returncode, r.stderr))
        r = run([vboxplot, "--dir=" + data, "--xmin=5", "--xmax=1"])
        check(r.returncode == 2 and "--xmax must be greater than --xmin" in r.stderr, r.stderr)
        r = run([vboxplot])
        check(r.returncode == 2 and "--dir" in r.stderr, "missing --dir")
        r = run([vboxplot, "--dir=" + os.path.join(tmp, "nowhere")])
        check(r.returncode == 4 and "nowhere" in r.stderr and "No such file" in r.stderr, r.stderr)
        r = run([vboxplot, "--dir=" + tmp])
        check(r.returncode == 4 and "no all_<step>.dat files" in r.stderr, r.stderr)
        r = run([vboxplot, "--dir=" + data, "--colormap=/nonexistent/cm.txt"])
        check(r.returncode == 4 and "/nonexistent/cm.txt" in r.stderr, r.stderr)
        with open(os.path.join(data, "all_0000009000.dat"), "w") as f:
            f.write("# columns id x y r\n1 0 0 oops\n")
        r = run([vboxplot, "--dir=" + data, "--format=png", "--dpi=30", "-q"])
        check(r.returncode == 4 and "all_0000009000.dat': line 2" in r.stderr, r.stderr)
        if shutil.which("ffmpeg") is None:
            r = run([vboxplot, "--dir=" + data, "--mp4=" + os.path.join(tmp, "a.mp4")])
            check(r.returncode == 2 and "needs ffmpeg" in r.stderr, r.stderr)
    print("vboxplot: pictures, formats, animation and exit codes as documented")


if __name__ == "__main__":
    main()
