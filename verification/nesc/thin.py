"""Thins NASA's NESC check-case time histories to what sixdof's tests compare.

Reads the unchanged CSVs of the NESC data set (the `cases/` folder of the shared data,
see README.md) and writes, per case and simulation, the compared columns every 0.5 s
to data/<case>/sim_NN.csv (the autopilot cases every 0.1 s, their output interval:
their manoeuvres' transients last tenths of a second, and the spread between NASA's
simulations within them is part of the comparison). Run from this folder:

    python3 thin.py /path/to/nesc/cases
"""
import csv
import os
import sys

CASES = {
    "01": "Atmos_01_DroppedSphere",
    "03": "Atmos_03_TumblingBrickDamping",
    "04": "Atmos_04_DroppedSphereRoundNonRotation",
    "05": "Atmos_05_DroppedSphereRoundRotation",
    "06": "Atmos_06_DroppedSphereEllipsoidalNoWind",
    "07": "Atmos_07_DroppedSphereSteadyWind",
    "08": "Atmos_08_DroppedSphere2DWindShear",
    "09": "Atmos_09_EastwardCannonball",
    "10": "Atmos_10_NorthwardCannonball",
    "11": "Atmos_11_TrimCheckSubsonicF16",
    "12": "Atmos_12_TrimCheckSupersonicF16",
    "13p1": "Atmos_13p1_SubsonicAltitudeChangeF16",
    "13p2": "Atmos_13p2_SubsonicAirspeedChangeF16",
    "13p4": "Atmos_13p4_SubsonicLateralSideStepF16",
    "15": "Atmos_15_CircleNorthPole",
}
COLUMNS = [
    "time",
    "altitudeMsl_ft",
    "latitude_deg",
    "longitude_deg",
    "feVelocity_ft_s_X",
    "feVelocity_ft_s_Y",
    "feVelocity_ft_s_Z",
    "eulerAngle_deg_Yaw",
    "eulerAngle_deg_Pitch",
    "eulerAngle_deg_Roll",
    "bodyAngularRateWrtEi_deg_s_Roll",
    "bodyAngularRateWrtEi_deg_s_Pitch",
    "bodyAngularRateWrtEi_deg_s_Yaw",
]
STEP = 0.5
# The cases whose time histories are kept at every output, 0.1 s.
EVERY_OUTPUT = {"13p1": 0.1, "13p2": 0.1, "13p4": 0.1, "15": 0.1}


def main(source):
    for case, folder in CASES.items():
        out_dir = os.path.join("data", "case" + case)
        os.makedirs(out_dir, exist_ok=True)
        step = EVERY_OUTPUT.get(case, STEP)
        for name in sorted(os.listdir(os.path.join(source, folder))):
            sim = name.split("_sim_")[1].split(".")[0]
            with open(os.path.join(source, folder, name), newline="") as f:
                rows = list(csv.DictReader(f))
            kept = [c for c in COLUMNS if c in rows[0]]
            with open(os.path.join(out_dir, "sim_" + sim + ".csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(kept)
                for row in rows:
                    t = float(row["time"])
                    k = round(t / step)
                    if abs(t - k * step) > 1e-5:  # sim_05 writes single-precision times
                        continue
                    w.writerow([repr(round(k * step, 6))] + [row[c].strip() for c in kept[1:]])


if __name__ == "__main__":
    main(sys.argv[1])
