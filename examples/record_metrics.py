"""Injury and exposure metrics of a seat record: three half-sine shocks of 3, 5 and 4 g
(100 ms) a few seconds apart, sampled at 1 kHz, as a measured record would be given.

Run: ``python examples/record_metrics.py``.  The test checks the DRI against its own
integration of the DRI model (8.4 Hz, ζ = 0.224, eq. 3.17–3.18).
"""
import numpy as np

import sms_mj

fs = 1000.0
t = np.arange(0.0, 12.0, 1.0 / fs)
az = np.zeros_like(t)
for start, peak_g in ((2.0, 3.0), (5.0, 5.0), (8.0, 4.0)):
    on = (t >= start) & (t <= start + 0.1)
    az[on] = peak_g * sms_mj.G * np.sin(np.pi * (t[on] - start) / 0.1)
record = sms_mj.SeatRecord(t, {"az": az}, label="three shocks")
m = sms_mj.metrics(record, exposure=sms_mj.Exposure(age=24, sex="male", hours_per_day=0.5))
print(f"impacts = {len(m.impacts)}")
print(f"peak_g = {m.peak_g:.4f}")
print(f"dri_max = {m.dri['max']:.5f}")
print(f"iso2631_5_R = {m.iso2631_5['R']:.5f}")
print(f"vdv_z = {m.iso2631_1['z']['vdv']:.5f}")
