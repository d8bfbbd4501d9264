#!/usr/bin/python3
"""Write the last position frame of an H5MD trajectory as CSV (x,y,z), for particles.initial_state."""
import argparse

import h5py
import numpy as np

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("trajectory")
parser.add_argument("csv")
args = parser.parse_args()
with h5py.File(args.trajectory, "r") as f:
    positions = f["/particles/all/position/value"][-1]
    strain = f["/particles/all/position/time"][-1]
np.savetxt(args.csv, positions, delimiter=",", header="x,y,z", comments="", fmt="%.17g")
print(f"wrote {args.csv}: {len(positions)} particles at strain {strain:.6g}")
