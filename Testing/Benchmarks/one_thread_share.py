#!/usr/bin/python3
"""Where a run on several threads has only its main thread working: the part of the run
that more cores would not shorten, by function and over time.

    perf record -F 999 -s -o run.data build/bin/DSCSegmentation IN out.vtu --threads 2 ...
    perf script -i run.data -F tid,time,ip,sym > run.txt
    /usr/bin/python3 Testing/Benchmarks/one_thread_share.py run.txt 999 [WINDOW_S]

A sample of the main thread (the process's first thread) counts as alone when no other
thread of the process has a sample within 1.2 sampling periods of it. Prints the run's
seconds, those alone, the functions that take most of them, and the windows of WINDOW_S
seconds (default 2) in which the main thread was alone for more than a third.
"""
import bisect
import collections
import re
import sys

if len(sys.argv) < 3:
    sys.exit(__doc__)
path, rate = sys.argv[1], float(sys.argv[2])
window = float(sys.argv[3]) if len(sys.argv) > 3 else 2.0
sample = re.compile(r"\s*(\d+)\s+([\d.]+):\s+\S+\s+(.*)")
threads = collections.defaultdict(list)
for line in open(path, errors="replace"):
    m = sample.match(line)
    if m:
        symbol = re.sub(r"\+0x[0-9a-f]+$", "", m.group(3).strip())
        threads[int(m.group(1))].append((float(m.group(2)), symbol))
if not threads:
    sys.exit("one_thread_share: no samples in " + path)
main = min(threads)  # the process's first thread has the lowest id
others = sorted(t for tid, s in threads.items() if tid != main for t, _ in s)
reach = 1.2 / rate
start = threads[main][0][0]
alone = collections.Counter()
windows = collections.defaultdict(lambda: [0, collections.Counter()])
for t, symbol in threads[main]:
    k = bisect.bisect_left(others, t - reach)
    if k < len(others) and others[k] <= t + reach:
        continue
    alone[symbol] += 1
    w = windows[int((t - start) / window)]
    w[0] += 1
    w[1][symbol] += 1
print("run %.1f s, main thread alone %.1f s" % (len(threads[main]) / rate, sum(alone.values()) / rate))
for symbol, n in alone.most_common(20):
    print("%7.2f s  %s" % (n / rate, symbol[:100]))
print("windows of %g s with the main thread alone for more than a third:" % window)
for w in sorted(windows):
    n, symbols = windows[w]
    if n / rate > window / 3:
        top = ", ".join("%s %d" % (s[:36], c) for s, c in symbols.most_common(3))
        print("%7.0f s  %.2f s alone  %s" % (w * window, n / rate, top))
