#!/usr/bin/python3
"""gamma0 of the y MSD two ways, for claim C14 (the paper's "diffusive regime after 30-70 strain").

    /usr/bin/python3 validation/paper/gamma0_single_origin.py RUN_DIR [RUN_DIR ...]

For each run's trajectory.h5 (frames after the warm-up): gamma0 as `lubdyn analyze` finds it
(MSD averaged over particles and every frame as a time origin, lags up to half the run), and
with the first frame as the only origin, as eq. 4.1 reads (Delta y from the steady-state start),
lags up to the whole run. Both use analyze's criterion: the smallest lag from which the local
slope d ln MSD / d ln tau, taken over a factor of ~2 in lag, stays within 0.85-1.15 up to half
the longest lag (docs/model.md section 8).
"""
import os
import sys

import h5py
import numpy as np


def gamma0(lag, msd):
    last = np.searchsorted(lag, 0.5 * lag[-1], side="right") - 1
    checks = (last - 1) // 2 + 1
    slopes = [np.log(msd[2 * k + 1] / msd[k]) / np.log(lag[2 * k + 1] / lag[k]) for k in range(checks)]
    for k in range(checks):
        if all(0.85 <= s <= 1.15 for s in slopes[k:]):
            return float(lag[k]), True
    return float(lag[last // 2]), False


print("run,gamma0_origin_averaged,diffusive,gamma0_single_origin,diffusive_single_origin")
for run in sys.argv[1:]:
    with h5py.File(os.path.join(run, "trajectory.h5"), "r") as f:
        y = f["/particles/all/position/value"][:, :, 1]
        t = f["/particles/all/position/time"][()]
    dt = t[1] - t[0]
    lags = np.arange(1, len(t) // 2 + 1)
    averaged = gamma0(lags * dt, np.array([((y[k:] - y[:-k]) ** 2).mean() for k in lags]))
    single = gamma0(np.arange(1, len(t)) * dt, ((y[1:] - y[0]) ** 2).mean(axis=1))
    print(f"{os.path.basename(os.path.normpath(run))},{averaged[0]:g},{averaged[1]},{single[0]:g},{single[1]}")
