"""The paper's published numbers (SEED.md): Tables 1-2 (CPU seconds on the HP9000/770), 3
(per-pixel discrepancy) and 4-5 (RMS error), for 16 / 64 / 256 samples per pixel."""

# SEED.md Tables 1, 2 (CPU seconds on the HP9000/770) and 4, 5 (RMS error; Table 5 reads as
# the 0-255 scale, Table 4 as 0-1), for 16 / 64 / 256 samples per pixel.
PAPER_TIMES = {
    "scene": {"Sobol": (29.60, 117.77, 470.07), "GFSR": (84.12, 348.82, 1445.78), "Good Lattice Points": (34.92, 138.88, 555.27),
              "Hammersley": (48.82, 193.94, 773.92), "rand() (HP-UX)": (43.56, 173.43, 693.82), "Jittered": (82.67, 327.87, 1308.39)},
    "zoneplate": {"Sobol": (7.95, 31.08, 123.49), "GFSR": (62.45, 258.95, 1080.48), "Good Lattice Points": (13.41, 52.91, 210.78),
                  "Hammersley": (33.95, 220.47, 1223.81), "rand() (HP-UX)": (22.05, 101.43, 349.52), "Jittered": (27.25, 107.89, 428.11)},
}
PAPER_RMSE = {
    "scene": {"Sobol": (0.045855, 0.020917, 0.008507), "GFSR": (0.037369, 0.012186, 0.005494),
              "Good Lattice Points": (0.051985, 0.023824, 0.013595), "Hammersley": (0.046697, 0.019056, 0.008477),
              "rand() (HP-UX)": (0.067935, 0.034250, 0.017520), "Jittered": (0.036483, 0.013496, 0.0)},
    "zoneplate": {"Sobol": (2.687021, 0.814257, 0.521840), "GFSR": (2.778503, 0.543694, 0.317586),
                  "Good Lattice Points": (3.417050, 0.666778, 0.355223), "Hammersley": (6.493344, 2.045505, 0.697995),
                  "rand() (HP-UX)": (12.397014, 6.184352, 3.117691), "Jittered": (4.009379, 1.069483, 0.0)},
}

# Table 3 of the paper (SEED.md): per-pixel discrepancy over 256 x 256 pixels. The paper does
# not say which discrepancy; its values sit below our L2-star and far below our D*, so both
# are reported beside it.
PAPER_TABLE3 = {
    "Sobol": (0.027519, 0.007785, 0.002139),
    "GFSR": (0.027524, 0.007887, 0.002575),
    "Good Lattice Points": (0.042400, 0.011252, 0.003330),
    "Hammersley": (0.043744, 0.013054, 0.003513),
    "rand() (HP-UX)": (0.087642, 0.060689, 0.053967),
    "Jittered": (0.041541, 0.015237, 0.005717),
}
