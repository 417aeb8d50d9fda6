#!/usr/bin/env python3
"""Compare a dam-break run's surge front (series.csv column) with Martin & Moyce (1952).
usage: compare_front.py SERIES_CSV [COLUMN] [a]"""
import csv, math, sys, os
series = sys.argv[1]
col = sys.argv[2] if len(sys.argv) > 2 else "front_x"
a = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
here = os.path.dirname(os.path.abspath(__file__))
shared = os.environ.get("FROUDE_SHARED_DIR", os.path.join(here, "..", "..", "shared"))
rows = list(csv.DictReader(open(series)))
t = [float(r["time"]) for r in rows]
x = [float(r[col]) for r in rows]
def interp(T):
    tt = T / math.sqrt(2 * 9.81 / a)
    for k in range(1, len(t)):
        if t[k] >= tt:
            w = (tt - t[k-1]) / (t[k] - t[k-1])
            return (x[k-1] + w * (x[k] - x[k-1])) / a
    return float("nan")
for f in ("mm_data_1.csv", "mm_data_2.csv"):
    for r in csv.reader(open(os.path.join(shared, "validation-data", f))):
        try: T, Z = float(r[0]), float(r[1])
        except ValueError: continue
        if T > 3.5: continue
        z = interp(T)
        print(f"{f}  T={T:5.3f}  Z_exp={Z:5.3f}  Z_sph={z:5.3f}  err={100*(z-Z)/Z:+5.1f} %")
