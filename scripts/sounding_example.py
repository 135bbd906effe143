#!/usr/bin/env python3
"""Writes the two example soundings of conf/examples/: one day's air in the
University of Wyoming's "Text: List" layout (standard-sounding.txt) and the
same levels as CSV (standard-sounding.csv).  They are NOT observations: the
temperature and pressure are the U.S. Standard Atmosphere 1976's (0 to 11 km
geopotential: T = 288.15 K - 6.5 K/km H, p = 101325 Pa (T / 288.15 K)^5.25588;
11 to 20 km: 216.65 K, p = 22632.06 Pa exp(-0.0341632 (H - 11 km) / 216.65)),
dry air, and the wind a stated profile: 8 kt from 250 deg true at sea level,
rising linearly to 48 kt from 290 deg at 12,000 m.  Rounded as the listing
prints: pressure to 0.1 hPa, height to 1 m, temperature to 0.1 degC, wind to
1 deg and 1 kt.

    python3 scripts/sounding_example.py conf/examples
"""
import math
import os
import sys

G0_M_OVER_R = 0.0341631947  # g_0 M_0 / R*, K/m (the 1976 standard)


def standard(h):
    """Temperature (K) and pressure (Pa) at geopotential height h (m)."""
    if h <= 11000.0:
        t = 288.15 - 0.0065 * h
        return t, 101325.0 * (t / 288.15) ** (G0_M_OVER_R / 0.0065)
    t11, p11 = standard(11000.0)
    return t11, p11 * math.exp(-G0_M_OVER_R * (h - 11000.0) / t11)


def wind(h):
    f = h / 12000.0
    return 250.0 + 40.0 * f, 8.0 + 40.0 * f


def levels():
    for h in range(0, 12001, 250):
        t, p = standard(float(h))
        d, s = wind(float(h))
        yield round(p / 100.0, 1), h, round(t - 273.15, 1), int(round(d)) % 360, int(round(s))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "conf/examples"
    note = ("Not an observation: the U.S. Standard Atmosphere 1976, dry, with a stated wind "
            "(8 kt from 250 deg at sea level to 48 kt from 290 deg at 12,000 m, linear); "
            "written by scripts/sounding_example.py")
    with open(os.path.join(out, "standard-sounding.txt"), "w") as f:
        f.write("00000 XMPL Example sounding: %s\n\n" % note)
        f.write("-" * 77 + "\n")
        f.write("   PRES   HGHT   TEMP   DWPT   RELH   MIXR   DRCT   SKNT   THTA   THTE   THTV\n")
        f.write("    hPa     m      C      C      %    g/kg    deg   knot     K      K      K \n")
        f.write("-" * 77 + "\n")
        for p, h, t, d, s in levels():
            f.write("%7.1f%7d%7.1f%7s%7s%7s%7d%7d%7s%7s%7s\n" % (p, h, t, "", "", "", d, s, "", "", ""))
        f.write("Station information and sounding indices\n")
        f.write("                         Station identifier: XMPL\n")
    with open(os.path.join(out, "standard-sounding.csv"), "w") as f:
        f.write("# %s\n" % note)
        f.write("geopotential_height (m),pressure (hPa),temperature (degC),"
                "wind_speed (kt),wind_direction (deg)\n")
        for p, h, t, d, s in levels():
            f.write("%d,%.1f,%.1f,%d,%d\n" % (h, p, t, s, d))


if __name__ == "__main__":
    main()
