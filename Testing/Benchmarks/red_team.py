#!/usr/bin/python3
"""Hostile inputs and faults against DSCSegmentation, as a red team tries them.

Usage: /usr/bin/python3 Testing/Benchmarks/red_team.py [BUILD_BIN_DIR] [DATA_DIR]
(defaults: build/bin and ../shared/data). Prints one row per case: what was tried, the
exit status, the seconds until the program answered, whether anything was left in the
output directory (or an earlier output changed), and the first line the program printed.
A case passes when it is refused (or handled) with a non-zero status below 128, within
10 s, leaving nothing; the last line counts the cases that do not.
"""
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bin"))
DATA = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "..", "shared", "data"))
SEG = os.path.join(BIN, "DSCSegmentation")
PHANTOM = os.path.join(BIN, "DSCPhantom")

work = tempfile.mkdtemp(prefix="dscseg-redteam-")
inputs = os.path.join(work, "in")
os.makedirs(inputs)
rows = []


def path(name):
    return os.path.join(inputs, name)


def run(args, timeout=60):
    start = time.time()
    try:
        p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
        return p.returncode, time.time() - start, p.stdout.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        return None, time.time() - start, "(still running after %d s)" % timeout


def answer(text):
    """The program's last line (its error, after any progress), the scratch paths shortened."""
    lines = text.strip().splitlines()
    line = lines[-1].replace(work + "/", "") if lines else ""
    return re.sub(r"(\d{4}_)[0-9.]{20,}(\.dcm)", r"\1...\2", line)  # the scanner's long UIDs


def listing(d):
    return sorted(os.listdir(d)) if os.path.isdir(d) else []


def case(name, args, expect_ok=False, prepare=None, check=None, timeout=60):
    """Runs DSCSegmentation with args (OUT in them is the output directory)."""
    out = os.path.join(work, "out")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    before = {}
    if prepare:
        prepare(out)
        before = {f: open(os.path.join(out, f), "rb").read() for f in listing(out)}
    full = [SEG] + [a.replace("OUT", out) for a in args]
    code, seconds, text = run(full, timeout)
    after = listing(out)
    left = [f for f in after if f not in before or open(os.path.join(out, f), "rb").read() != before[f]]
    if expect_ok:
        ok = code == 0 and (check is None or check(out, text))
    else:
        ok = code is not None and 0 < code < 128 and seconds < 10 and not left and (check is None or check(out, text))
    rows.append((name, code, seconds, ",".join(left) if left and not expect_ok else "-", answer(text), ok))


def phantom(name, size=24, extra=()):
    subprocess.run([PHANTOM, path(name), path("truth_" + name), "--size", str(size), *extra],
                   stdout=subprocess.DEVNULL, check=True)
    return path(name)


def write(name, data):
    with open(path(name), "wb") as f:
        f.write(data)
    return path(name)


def tiff(pages):
    f = bytearray(b"II") + struct.pack("<HI", 42, 8)
    for p, (bits, fmt) in enumerate(pages):
        ifd = len(f)
        data = ifd + 2 + 9 * 12 + 4
        nb = max(1, 64 * bits // 8)
        f += struct.pack("<H", 9)
        for tag, typ, val in [(256, 3, 8), (257, 3, 8), (258, 3, bits), (259, 3, 1), (262, 3, 1), (273, 4, data),
                              (277, 3, 1), (279, 4, nb), (339, 3, fmt)]:
            f += struct.pack("<HHII", tag, typ, 1, val)
        f += struct.pack("<I", data + nb if p + 1 < len(pages) else 0)
        f += bytes((b * 7 + p * 13) % 256 for b in range(nb))
    return bytes(f)


P = phantom("p.nrrd")
P_NII = phantom("p.nii")
P_MHA = phantom("p.mha")
OUT = "OUT/o.vtu"

# 1-2: truncated and corrupt files.
dicom = os.path.join(DATA, "dicom_mr_t1_sag")
if os.path.isdir(dicom):
    for cut in (132, 3000, 130000, 138000):
        d = path("dicom_cut_%d" % cut)
        shutil.copytree(dicom, d)
        victim = sorted(f for f in os.listdir(d) if f.startswith("0013_"))[0]
        with open(os.path.join(d, victim), "rb") as f:
            head = f.read(cut)
        with open(os.path.join(d, victim), "wb") as f:
            f.write(head)
        case("DICOM series, one slice cut to %d bytes" % cut, [d, OUT])
else:
    rows.append(("DICOM cases skipped: %s absent" % dicom, None, 0, "-", "", True))
for src, name in ((P_MHA, "cut.mha"), (P_NII, "cut.nii")):
    data = open(src, "rb").read()
    case("%s cut to 70 %%" % name, [write(name, data[: int(len(data) * 0.7)]), OUT, "--info"])
case("multi-page TIFF, a float page among uint8", [write("mixed.tif", tiff([(8, 1), (8, 1), (32, 3), (8, 1)])), OUT])
case("multi-page TIFF cut short", [write("cut.tif", tiff([(8, 1)] * 4)[:-100]), OUT])
case("1-bit TIFF", [write("b1.tif", tiff([(1, 1)] * 4)), OUT])
case("int32 TIFF (read, not zeros)", [write("i32.tif", tiff([(32, 2)] * 4)), OUT, "--info"], expect_ok=True,
     check=lambda o, t: "int voxels" in t)

# 3: outputs that would replace the input or each other.
case("--labelmap = the input", [P, OUT, "--labelmap", P])
case("--stats = the input", [P, OUT, "--stats", P])
case("--returnparameterfile = the input", [P, OUT, "--returnparameterfile", P])
case("--probability map = an output", [P, OUT, "--probability", P + ",OUT/o.vtu"])
case("--stats = the mesh", [P, OUT, "--stats", OUT])
case("--labelmap and --stats one file", [P, OUT, "--labelmap", "OUT/x.nrrd", "--stats", "OUT/x.nrrd"])


# 4-5: signals while writing, failures after other outputs, earlier outputs kept.
def signal_case(name, sig, expect_left):
    out = os.path.join(work, "out")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    big = phantom("big.nrrd", 64, ("--noise-variance", "0.01"))
    args = [SEG, big, os.path.join(out, "o.vtu"), "--quiet", "--export",
            ",".join(os.path.join(out, n) for n in ("s.stl", "x.xdmf", "t.node", "m.msh", "a.inp"))]
    start = time.time()
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    while p.poll() is None and not any(".dscseg-tmp-" in f for f in listing(out)):
        time.sleep(0.001)
    p.send_signal(sig)
    text = p.communicate()[0].decode("utf-8", "replace")
    left = listing(out)
    code = p.returncode
    ok = code != 0 and (bool(left) if expect_left else not left)
    if expect_left:  # the next run on those paths clears the killed run's temporary files
        subprocess.run(args[:4], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        ok = ok and not any(".dscseg-tmp-" in f for f in listing(out))
    rows.append((name, code, time.time() - start, ",".join(left) or "-", answer(text), ok))


signal_case("SIGTERM as the first output is staged", signal.SIGTERM, False)
signal_case("SIGHUP as the first output is staged", signal.SIGHUP, False)
signal_case("SIGKILL as the first output is staged, then a rerun", signal.SIGKILL, True)


def earlier_outputs(out):
    subprocess.run([SEG, P, os.path.join(out, "o.vtu"), "--quiet", "--stats", os.path.join(out, "s.json")],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)


P2 = phantom("p2.nrrd", 24, ("--noise-variance", "0.02", "--seed", "3"))
case("--stats /dev/full, earlier o.vtu kept", [P2, OUT, "--stats", "/dev/full", "--quiet"], prepare=earlier_outputs)
case("stats name too long, earlier o.vtu kept", [P2, OUT, "--stats", "OUT/" + "s" * 250 + ".json"],
     prepare=earlier_outputs)
case("output name of 249 characters (legal alone)", [P, "OUT/" + "n" * 245 + ".vtu"])


def read_only(out):
    earlier_outputs(out)
    os.chmod(os.path.join(out, "o.vtu"), 0o444)


case("read-only existing output", [P, OUT, "--quiet"], prepare=read_only)

# 6: runs that would not end.
case("--fem-quality --fem-min-dihedral 25", [P, OUT, "--fem-quality", "--fem-min-dihedral", "25"])
case("--spacing 0.001,1,1000", [P, OUT, "--spacing", "0.001,1,1000"])
case("--spacing 1e-300,1,1", [P, OUT, "--spacing", "1e-300,1,1"])
case("--spacing 1e300,1,1", [P, OUT, "--spacing", "1e300,1,1"])
case("--edge-length 1e-9", [P, OUT, "--edge-length", "1e-9"])
case("--edge-length 1e9", [P, OUT, "--edge-length", "1e9"])
P160 = phantom("p160.nrrd", 160)
case("160^3 at --edge-length 0.5 under --memory-limit 1000", [P160, OUT, "--edge-length", "0.5", "--memory-limit", "1000"])

# 7: file reads through a header; inputs that block.
for target, label in (("/etc/passwd", "absolute"), ("../../../../etc/shadow", "relative"), ("/dev/urandom", "device")):
    nhdr = "NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 4 4 4\nencoding: raw\ndata file: %s\n\n" % target
    case("NRRD data file %s (%s)" % (target, label), [write("h_%s.nhdr" % label, nhdr.encode()), OUT, "--info"])
mhd = "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\nElementDataFile = /etc/passwd\n"
case("MetaImage ElementDataFile = /etc/passwd", [write("h.mhd", mhd.encode()), OUT, "--info"])
fifo = path("fifo.nrrd")
os.mkfifo(fifo)
case("a FIFO as input", [fifo, OUT], timeout=15)

# Smaller ones: wrong messages, silent acceptances.
case("a 1x1x1 image", [write("one.nrrd", b"NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n"
                                        b"endian: little\n\n" + struct.pack("<f", 1.0)), OUT])
case("a double voxel of 1e300", [write("big.nrrd", b"NRRD0004\ntype: double\ndimension: 3\nsizes: 4 4 4\n"
                                                   b"encoding: raw\nendian: little\n\n" +
                                       struct.pack("<64d", 1e300, *range(63))), OUT])
case("origin 1e300", [write("far.nrrd", b"NRRD0004\ntype: double\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n"
                                        b"endian: little\nspace: left-posterior-superior\nspace origin: (1e300,0,0)\n"
                                        b"space directions: (1,0,0) (0,1,0) (0,0,1)\n\n" + struct.pack("<64d", *range(64))),
                      OUT, "--quiet"])
case("a shearing direction matrix",
     [write("shear.nrrd", b"NRRD0004\ntype: unsigned char\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 4 4\n"
                          b"space directions: (1,0,0) (0.5,1,0) (0,0,1)\nencoding: raw\n\n" + bytes(range(64))), OUT])
broken = bytearray(open(P_NII, "rb").read())
broken[40:42] = struct.pack("<h", 9)
case("NIfTI with dim[0] = 9 (library chatter)", [write("bad.nii", bytes(broken)), OUT, "--info"],
     check=lambda o, t: "** ERROR" not in t and len(t.strip().splitlines()) == 1)
case("--probability-1 and -3 without -2", [P, OUT, "--probability-1", P, "--probability-3", P])
zero = write("zero.nrrd", b"NRRD0004\ntype: float\ndimension: 3\nsizes: 24 24 24\nencoding: raw\nendian: little\n\n" +
             bytes(4 * 24 ** 3))
case("probability maps zero everywhere", [P, OUT, "--probability", zero + "," + zero])
case("--window 5,6 (nothing inside)", [P, OUT, "--window", "5,6"])
case("--phases ''", [P, OUT, "--phases", ""])
case("--phases 300", [P, OUT, "--phases", "300"])
case("unknown option", [P, OUT, "--frobnicate"])
case("--quiet with --returnparameterfile (no Slicer progress)", [P, OUT, "--quiet", "--returnparameterfile", "OUT/r.txt"],
     expect_ok=True, check=lambda o, t: "<filter-" not in t)

# What the reader fuzzer found (Testing/Fuzz/regressions: the first byte picks the format).
found = os.path.join(ROOT, "Testing", "Fuzz", "regressions", "ImageReaderFuzzer")
for name, label, suffix in (("nrrd-gzip-without-blank-line", "NRRD without the blank line before its data (NrrdIO aborted)", ".nrrd"),
                            ("tiff-bogus-page-chain", "TIFF with a bogus page chain (libtiff hung)", ".tif")):
    case(label, [write(name + suffix, open(os.path.join(found, name), "rb").read()[1:]), OUT, "--info"])
unknown_vr = path("unknown_vr")
os.makedirs(unknown_vr)
slice_bytes = open(os.path.join(found, "dicom-unknown-vr"), "rb").read()[1:]
for k in (1, 2):
    with open(os.path.join(unknown_vr, "%04d.dcm" % k), "wb") as f:
        f.write(slice_bytes)
case("DICOM element of unknown VR (GDCM allocated 800 MB)", [unknown_vr, OUT, "--info"])

# The Python module: the CLI's checks.
env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(BIN), "python"))
for label, expr in (("zeros", "numpy.zeros((10,10,10), numpy.float32)"),
                    ("NaN", "numpy.full((10,10,10), numpy.nan, numpy.float32)")):
    script = ("import numpy, dscseg\ntry:\n  dscseg.segment(%s)\n  print('accepted')\nexcept ValueError as e:\n"
              "  print('refused:', e)\n" % expr)
    start = time.time()
    p = subprocess.run(["/usr/bin/python3", "-c", script], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env)
    text = p.stdout.decode().strip()
    rows.append(("Python dscseg.segment on all-%s 10^3" % label, p.returncode, time.time() - start, "-", text,
                 p.returncode == 0 and text.startswith("refused")))

print("| case | exit | s | left | answer |\n|---|---:|---:|---|---|")
for name, code, seconds, left, first, ok in rows:
    print("| %s%s | %s | %.2f | %s | %s |" % (name, "" if ok else " **FAILS**", code, seconds, left,
                                             first.replace("|", "\\|")[:150]))
failed = [r for r in rows if not r[5]]
print("\n%d cases, %d not handled" % (len(rows), len(failed)))
shutil.rmtree(work, ignore_errors=True)
sys.exit(1 if failed else 0)
