#!/usr/bin/python3
"""The longest time between two progress values of a segmentation, as a Python caller
(or the ITK filter, or Slicer without the CLI's re-sends) sees them.

    /usr/bin/python3 Testing/Benchmarks/progress_gaps.py build/python IMAGE.nrrd [PHASES]

IMAGE: a NRRD with its data inline (raw or gzip; uint8, uint16 or float), rescaled
min-max to [0, 1] as the CLI does. Prints the run's seconds, the number of values and
the five longest gaps with the fraction reported before each.
"""
import gzip
import sys
import time

import numpy as np

sys.path.insert(0, sys.argv[1])
import dscseg  # noqa: E402

raw = open(sys.argv[2], "rb").read()
end = raw.index(b"\n\n") + 2
fields = dict(line.split(": ", 1) for line in raw[:end].decode().splitlines()[1:] if ": " in line)
types = {"uint8": np.uint8, "unsigned char": np.uint8, "uint16": np.uint16, "ushort": np.uint16, "float": np.float32}
if fields.get("encoding") not in ("raw", "gzip") or fields.get("type") not in types or "data file" in fields:
    sys.exit("progress_gaps: an inline raw or gzip NRRD of uint8, uint16 or float is needed")
body = gzip.decompress(raw[end:]) if fields["encoding"] == "gzip" else raw[end:]
size = [int(x) for x in fields["sizes"].split()]
image = np.frombuffer(body, types[fields["type"]]).reshape(size[2], size[1], size[0]).astype(np.float32)
image = (image - image.min()) / max(float(image.max() - image.min()), 1e-30)

times, fractions = [time.monotonic()], [0.0]


def heard(fraction, iteration):
    times.append(time.monotonic())
    fractions.append(fraction)
    return True


dscseg.segment(image, phases=int(sys.argv[3]) if len(sys.argv) > 3 else 3, progress=heard)
times.append(time.monotonic())
fractions.append(1.0)
gaps = np.diff(times)
top = np.argsort(gaps)[::-1][:5]
print(f"{sys.argv[2]}: {times[-1] - times[0]:.1f} s, {len(times) - 2} progress values; longest gaps: "
      + ", ".join(f"{gaps[k]:.2f} s after {fractions[k]:.3f}" for k in top))
