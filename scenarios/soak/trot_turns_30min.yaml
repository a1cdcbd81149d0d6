# Soak: 30 minutes of short-swing trotting with turns, on flat ground, for memory growth.
# One 60 s cycle, repeated 30 times from t = 2 s (so every simulated minute ends at the same
# point of the cycle): forward at 40 % stick for 10 s; rotation mode (right-stick click),
# turn left 10 s, turn right 10 s; linear mode again, sideways left 10 s, sideways right 10 s;
# trotting in place for the rest. `hyperdog bench --soak` runs it and prints the process's RSS
# every simulated minute (tests/README.md, "Soak").
name: trot_turns_30min
description: "Soak: 30 min of short-swing trotting (forward, turning left and right, sideways left and right, in place), a 60 s cycle repeated 30 times, then stop."
model: ../../models/hyperdog.urdf
seed: 7
duration_s: 1800.0
initial:
  drop_m: 0.002
gamepad:
  rate_Hz: 20
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    # cycle 1: t = 2 to 62 s
    - {t: 2, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 12, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 13, tap: right_stick}
    - {t: 14, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 24, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 34, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 35, tap: right_stick}
    - {t: 36, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 46, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 56, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 2: t = 62 to 122 s
    - {t: 62, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 72, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 73, tap: right_stick}
    - {t: 74, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 84, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 94, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 95, tap: right_stick}
    - {t: 96, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 106, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 116, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 3: t = 122 to 182 s
    - {t: 122, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 132, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 133, tap: right_stick}
    - {t: 134, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 144, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 154, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 155, tap: right_stick}
    - {t: 156, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 166, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 176, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 4: t = 182 to 242 s
    - {t: 182, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 192, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 193, tap: right_stick}
    - {t: 194, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 204, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 214, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 215, tap: right_stick}
    - {t: 216, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 226, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 236, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 5: t = 242 to 302 s
    - {t: 242, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 252, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 253, tap: right_stick}
    - {t: 254, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 264, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 274, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 275, tap: right_stick}
    - {t: 276, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 286, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 296, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 6: t = 302 to 362 s
    - {t: 302, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 312, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 313, tap: right_stick}
    - {t: 314, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 324, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 334, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 335, tap: right_stick}
    - {t: 336, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 346, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 356, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 7: t = 362 to 422 s
    - {t: 362, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 372, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 373, tap: right_stick}
    - {t: 374, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 384, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 394, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 395, tap: right_stick}
    - {t: 396, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 406, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 416, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 8: t = 422 to 482 s
    - {t: 422, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 432, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 433, tap: right_stick}
    - {t: 434, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 444, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 454, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 455, tap: right_stick}
    - {t: 456, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 466, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 476, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 9: t = 482 to 542 s
    - {t: 482, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 492, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 493, tap: right_stick}
    - {t: 494, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 504, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 514, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 515, tap: right_stick}
    - {t: 516, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 526, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 536, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 10: t = 542 to 602 s
    - {t: 542, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 552, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 553, tap: right_stick}
    - {t: 554, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 564, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 574, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 575, tap: right_stick}
    - {t: 576, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 586, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 596, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 11: t = 602 to 662 s
    - {t: 602, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 612, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 613, tap: right_stick}
    - {t: 614, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 624, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 634, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 635, tap: right_stick}
    - {t: 636, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 646, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 656, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 12: t = 662 to 722 s
    - {t: 662, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 672, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 673, tap: right_stick}
    - {t: 674, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 684, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 694, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 695, tap: right_stick}
    - {t: 696, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 706, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 716, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 13: t = 722 to 782 s
    - {t: 722, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 732, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 733, tap: right_stick}
    - {t: 734, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 744, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 754, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 755, tap: right_stick}
    - {t: 756, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 766, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 776, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 14: t = 782 to 842 s
    - {t: 782, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 792, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 793, tap: right_stick}
    - {t: 794, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 804, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 814, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 815, tap: right_stick}
    - {t: 816, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 826, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 836, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 15: t = 842 to 902 s
    - {t: 842, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 852, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 853, tap: right_stick}
    - {t: 854, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 864, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 874, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 875, tap: right_stick}
    - {t: 876, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 886, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 896, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 16: t = 902 to 962 s
    - {t: 902, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 912, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 913, tap: right_stick}
    - {t: 914, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 924, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 934, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 935, tap: right_stick}
    - {t: 936, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 946, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 956, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 17: t = 962 to 1022 s
    - {t: 962, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 972, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 973, tap: right_stick}
    - {t: 974, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 984, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 994, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 995, tap: right_stick}
    - {t: 996, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1006, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1016, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 18: t = 1022 to 1082 s
    - {t: 1022, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1032, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1033, tap: right_stick}
    - {t: 1034, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1044, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1054, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1055, tap: right_stick}
    - {t: 1056, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1066, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1076, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 19: t = 1082 to 1142 s
    - {t: 1082, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1092, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1093, tap: right_stick}
    - {t: 1094, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1104, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1114, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1115, tap: right_stick}
    - {t: 1116, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1126, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1136, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 20: t = 1142 to 1202 s
    - {t: 1142, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1152, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1153, tap: right_stick}
    - {t: 1154, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1164, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1174, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1175, tap: right_stick}
    - {t: 1176, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1186, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1196, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 21: t = 1202 to 1262 s
    - {t: 1202, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1212, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1213, tap: right_stick}
    - {t: 1214, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1224, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1234, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1235, tap: right_stick}
    - {t: 1236, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1246, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1256, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 22: t = 1262 to 1322 s
    - {t: 1262, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1272, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1273, tap: right_stick}
    - {t: 1274, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1284, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1294, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1295, tap: right_stick}
    - {t: 1296, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1306, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1316, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 23: t = 1322 to 1382 s
    - {t: 1322, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1332, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1333, tap: right_stick}
    - {t: 1334, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1344, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1354, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1355, tap: right_stick}
    - {t: 1356, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1366, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1376, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 24: t = 1382 to 1442 s
    - {t: 1382, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1392, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1393, tap: right_stick}
    - {t: 1394, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1404, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1414, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1415, tap: right_stick}
    - {t: 1416, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1426, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1436, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 25: t = 1442 to 1502 s
    - {t: 1442, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1452, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1453, tap: right_stick}
    - {t: 1454, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1464, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1474, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1475, tap: right_stick}
    - {t: 1476, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1486, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1496, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 26: t = 1502 to 1562 s
    - {t: 1502, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1512, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1513, tap: right_stick}
    - {t: 1514, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1524, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1534, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1535, tap: right_stick}
    - {t: 1536, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1546, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1556, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 27: t = 1562 to 1622 s
    - {t: 1562, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1572, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1573, tap: right_stick}
    - {t: 1574, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1584, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1594, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1595, tap: right_stick}
    - {t: 1596, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1606, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1616, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 28: t = 1622 to 1682 s
    - {t: 1622, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1632, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1633, tap: right_stick}
    - {t: 1634, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1644, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1654, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1655, tap: right_stick}
    - {t: 1656, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1666, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1676, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 29: t = 1682 to 1742 s
    - {t: 1682, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1692, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1693, tap: right_stick}
    - {t: 1694, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1704, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1714, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1715, tap: right_stick}
    - {t: 1716, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1726, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1736, axis: right_x, ramp_to: 0.0, over: 0.5}
    # cycle 30: t = 1742 to 1802 s
    - {t: 1742, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 1752, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 1753, tap: right_stick}
    - {t: 1754, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1764, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1774, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1775, tap: right_stick}
    - {t: 1776, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 1786, axis: right_x, ramp_to: 0.6, over: 1.0}
    - {t: 1796, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 1797, tap: back}
telemetry:
  rate_Hz: 10     # 18,001 rows, about 49 MB; the bundled scenarios' 100 Hz would write 0.5 GB
expect:
  - no_fall: {}
  - max_tilt: {max_deg: 10}
  - height: {min_m: 0.2, max_m: 0.26, from_s: 2}
  - max_stance_slip: {max_m: 0.075}   # per controller stance (linear swings): 0.065 at this seed, in a sideways part (an early partner touchdown drags the unloaded stance paw, controller/README.md)
  # The first cycle and the last still do what they are told.
  - distance: {min_m: 1.0, direction_deg: 0, from_s: 2, to_s: 13, name: forward_first}
  - heading_change: {min_deg: 150, from_s: 14, to_s: 24, name: left_first}
  - heading_change: {max_deg: -150, from_s: 24, to_s: 34, name: right_first}
  - distance: {min_m: 0.3, from_s: 36, to_s: 46, name: sideways_first}
  - heading_change: {min_deg: 150, from_s: 1754, to_s: 1764, name: left_last}
  - heading_change: {max_deg: -150, from_s: 1764, to_s: 1774, name: right_last}
  - distance: {min_m: 0.3, from_s: 1776, to_s: 1786, name: sideways_last}
  - event: {event: stopped, within_s: 1.5, after: 1797}
