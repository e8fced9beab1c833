\ PolycubeLayout step final
\ 72 integer variables, 152 rows, 0 pair terms; objective constant 9721.1733333333323
Minimize
 obj: - 32.000000000000007 y1 - 32.000000000000007 y2 - 10.666666666666666 z2 - 10.666666666666666 z3 - 21.333333333333332 x4 - 32.000000000000007 y4 - 10.666666666666666 z4 - 21.333333333333332 x5
    - 10.666666666666666 z5 - 42.666666666666664 x6 - 32.000000000000007 y6 - 12.799999999999999 z6 - 42.666666666666664 x7 - 12.799999999999999 z7 - 42.666666666666664 x8 - 32.000000000000007 y8
    - 32 z8 - 42.666666666666664 x9 - 32 z9 - 21.333333333333332 x10 - 32.000000000000007 y10 - 32 z10 - 21.333333333333332 x11 - 32 z11
    - 64 x12 - 64 x13 - 32.000000000000007 y13 - 64 x14 - 32.000000000000007 y14 - 12.799999999999999 z14 - 64 x15 - 12.799999999999999 z15
    + 9721.1733333333323 __constant + [ 2 x0 ^2 + 2 y0 ^2 + 2 z0 ^2 + 2 x1 ^2 + 2 y1 ^2 + 2 z1 ^2 + 2 x2 ^2 + 2 y2 ^2
    + 2 z2 ^2 + 2 x3 ^2 + 2 y3 ^2 + 2 z3 ^2 + 2 x4 ^2 + 2 y4 ^2 + 2 z4 ^2 + 2 x5 ^2
    + 2 y5 ^2 + 2 z5 ^2 + 2 x6 ^2 + 2 y6 ^2 + 2 z6 ^2 + 2 x7 ^2 + 2 y7 ^2 + 2 z7 ^2
    + 2 x8 ^2 + 2 y8 ^2 + 2 z8 ^2 + 2 x9 ^2 + 2 y9 ^2 + 2 z9 ^2 + 2 x10 ^2 + 2 y10 ^2
    + 2 z10 ^2 + 2 x11 ^2 + 2 y11 ^2 + 2 z11 ^2 + 2 x12 ^2 + 2 y12 ^2 + 2 z12 ^2 + 2 x13 ^2
    + 2 y13 ^2 + 2 z13 ^2 + 2 x14 ^2 + 2 y14 ^2 + 2 z14 ^2 + 2 x15 ^2 + 2 y15 ^2 + 2 z15 ^2 ] / 2
Subject To
 collinear_e0_x: 1 x3 - 1 x2 = 0
 collinear_e0_z: 1 z3 - 1 z2 = 0
 length_e0: 1 y2 - 1 y3 >= 1
 collinear_e1_x: 1 x2 - 1 x1 = 0
 collinear_e1_y: 1 y2 - 1 y1 = 0
 length_e1: - 1 z1 + 1 z2 >= 1
 collinear_e2_x: 1 x1 - 1 x0 = 0
 collinear_e2_z: 1 z1 - 1 z0 = 0
 length_e2: - 1 y0 + 1 y1 >= 1
 collinear_e3_x: 1 x0 - 1 x3 = 0
 collinear_e3_y: 1 y0 - 1 y3 = 0
 length_e3: 1 z3 - 1 z0 >= 1
 collinear_e4_y: 1 y2 - 1 y4 = 0
 collinear_e4_z: 1 z2 - 1 z4 = 0
 length_e4: 1 x4 - 1 x2 >= 1
 collinear_e5_y: 1 y5 - 1 y3 = 0
 collinear_e5_z: 1 z5 - 1 z3 = 0
 length_e5: - 1 x3 + 1 x5 >= 1
 collinear_e6_y: 1 y0 - 1 y12 = 0
 collinear_e6_z: 1 z0 - 1 z12 = 0
 length_e6: 1 x12 - 1 x0 >= 1
 collinear_e7_x: 1 x5 - 1 x4 = 0
 collinear_e7_z: 1 z5 - 1 z4 = 0
 length_e7: 1 y4 - 1 y5 >= 1
 collinear_e8_y: 1 y1 - 1 y13 = 0
 collinear_e8_z: 1 z1 - 1 z13 = 0
 length_e8: 1 x13 - 1 x1 >= 1
 collinear_e9_x: 1 x5 - 1 x11 = 0
 collinear_e9_y: 1 y5 - 1 y11 = 0
 length_e9: 1 z11 - 1 z5 >= 1
 collinear_e10_x: 1 x4 - 1 x10 = 0
 collinear_e10_y: 1 y4 - 1 y10 = 0
 length_e10: 1 z10 - 1 z4 >= 1
 collinear_e11_x: 1 x7 - 1 x6 = 0
 collinear_e11_z: 1 z7 - 1 z6 = 0
 length_e11: 1 y6 - 1 y7 >= 1
 collinear_e12_x: 1 x6 - 1 x8 = 0
 collinear_e12_y: 1 y6 - 1 y8 = 0
 length_e12: 1 z8 - 1 z6 >= 1
 collinear_e13_x: 1 x8 - 1 x9 = 0
 collinear_e13_z: 1 z8 - 1 z9 = 0
 length_e13: - 1 y9 + 1 y8 >= 1
 collinear_e14_x: 1 x9 - 1 x7 = 0
 collinear_e14_y: 1 y9 - 1 y7 = 0
 length_e14: - 1 z7 + 1 z9 >= 1
 collinear_e15_x: 1 x11 - 1 x10 = 0
 collinear_e15_z: 1 z11 - 1 z10 = 0
 length_e15: 1 y10 - 1 y11 >= 1
 collinear_e16_y: 1 y10 - 1 y8 = 0
 collinear_e16_z: 1 z10 - 1 z8 = 0
 length_e16: 1 x8 - 1 x10 >= 1
 collinear_e17_y: 1 y9 - 1 y11 = 0
 collinear_e17_z: 1 z9 - 1 z11 = 0
 length_e17: - 1 x11 + 1 x9 >= 1
 collinear_e18_x: 1 x12 - 1 x13 = 0
 collinear_e18_z: 1 z12 - 1 z13 = 0
 length_e18: 1 y13 - 1 y12 >= 1
 collinear_e19_x: 1 x13 - 1 x14 = 0
 collinear_e19_y: 1 y13 - 1 y14 = 0
 length_e19: 1 z14 - 1 z13 >= 1
 collinear_e20_x: 1 x12 - 1 x15 = 0
 collinear_e20_y: 1 y12 - 1 y15 = 0
 length_e20: 1 z15 - 1 z12 >= 1
 collinear_e21_x: 1 x14 - 1 x15 = 0
 collinear_e21_z: 1 z14 - 1 z15 = 0
 length_e21: - 1 y15 + 1 y14 >= 1
 collinear_e22_y: 1 y6 - 1 y14 = 0
 collinear_e22_z: 1 z6 - 1 z14 = 0
 length_e22: 1 x14 - 1 x6 >= 1
 collinear_e23_y: 1 y15 - 1 y7 = 0
 collinear_e23_z: 1 z15 - 1 z7 = 0
 length_e23: - 1 x7 + 1 x15 >= 1
 plane_f0_c3: 1 x3 - 1 x0 = 0
 plane_f0_c2: 1 x2 - 1 x0 = 0
 plane_f0_c1: 1 x1 - 1 x0 = 0
 plane_f1_c2: 1 y2 - 1 y1 = 0
 plane_f1_c4: 1 y4 - 1 y1 = 0
 plane_f1_c10: 1 y10 - 1 y1 = 0
 plane_f1_c8: 1 y8 - 1 y1 = 0
 plane_f1_c6: 1 y6 - 1 y1 = 0
 plane_f1_c14: 1 y14 - 1 y1 = 0
 plane_f1_c13: 1 y13 - 1 y1 = 0
 plane_f2_c12: 1 y12 - 1 y0 = 0
 plane_f2_c15: 1 y15 - 1 y0 = 0
 plane_f2_c7: 1 y7 - 1 y0 = 0
 plane_f2_c9: 1 y9 - 1 y0 = 0
 plane_f2_c11: 1 y11 - 1 y0 = 0
 plane_f2_c5: 1 y5 - 1 y0 = 0
 plane_f2_c3: 1 y3 - 1 y0 = 0
 plane_f3_c3: 1 z3 - 1 z2 = 0
 plane_f3_c5: 1 z5 - 1 z2 = 0
 plane_f3_c4: 1 z4 - 1 z2 = 0
 plane_f4_c1: 1 z1 - 1 z0 = 0
 plane_f4_c13: 1 z13 - 1 z0 = 0
 plane_f4_c12: 1 z12 - 1 z0 = 0
 plane_f5_c5: 1 x5 - 1 x4 = 0
 plane_f5_c11: 1 x11 - 1 x4 = 0
 plane_f5_c10: 1 x10 - 1 x4 = 0
 plane_f6_c8: 1 x8 - 1 x6 = 0
 plane_f6_c9: 1 x9 - 1 x6 = 0
 plane_f6_c7: 1 x7 - 1 x6 = 0
 plane_f7_c10: 1 z10 - 1 z8 = 0
 plane_f7_c11: 1 z11 - 1 z8 = 0
 plane_f7_c9: 1 z9 - 1 z8 = 0
 plane_f8_c13: 1 x13 - 1 x12 = 0
 plane_f8_c14: 1 x14 - 1 x12 = 0
 plane_f8_c15: 1 x15 - 1 x12 = 0
 plane_f9_c7: 1 z7 - 1 z6 = 0
 plane_f9_c15: 1 z15 - 1 z6 = 0
 plane_f9_c14: 1 z14 - 1 z6 = 0
 aligned_p13_y: 1 y4 - 1 y6 = 0
 aligned_p13_z: 1 z4 - 1 z6 = 0
 aligned_p15_y: 1 y5 - 1 y7 = 0
 aligned_p15_z: 1 z5 - 1 z7 = 0
 kept_k0_y: 1 y4 - 1 y6 = 0
 kept_k1_y: 1 y4 - 1 y13 = 0
 kept_k2_y: 1 y5 - 1 y7 = 0
 kept_k3_y: 1 y5 - 1 y12 = 0
 kept_k4_z: 1 z4 - 1 z6 = 0
 kept_k5_z: 1 z5 - 1 z7 = 0
 dummy0_on_f6: 1 dx0 - 1 x6 = 0
 dummy0_line_y: 1 dy0 - 1 y4 = 0
 dummy0_line_z: 1 dz0 - 1 z4 = 0
 dummy0_length: 1 dx0 - 1 x4 >= 1
 dummy1_on_f6: 1 dx1 - 1 x6 = 0
 dummy1_line_y: 1 dy1 - 1 y5 = 0
 dummy1_line_z: 1 dz1 - 1 z5 = 0
 dummy1_length: 1 dx1 - 1 x5 >= 1
 dummy2_on_f4: 1 dz2 - 1 z0 = 0
 dummy2_line_x: 1 dx2 - 1 x5 = 0
 dummy2_line_y: 1 dy2 - 1 y5 = 0
 dummy2_length: - 1 dz2 + 1 z5 >= 1
 dummy3_on_f4: 1 dz3 - 1 z0 = 0
 dummy3_line_x: 1 dx3 - 1 x4 = 0
 dummy3_line_y: 1 dy3 - 1 y4 = 0
 dummy3_length: - 1 dz3 + 1 z4 >= 1
 dummy4_on_f4: 1 dz4 - 1 z0 = 0
 dummy4_line_x: 1 dx4 - 1 x6 = 0
 dummy4_line_y: 1 dy4 - 1 y6 = 0
 dummy4_length: - 1 dz4 + 1 z6 >= 1
 dummy5_on_f4: 1 dz5 - 1 z0 = 0
 dummy5_line_x: 1 dx5 - 1 x7 = 0
 dummy5_line_y: 1 dy5 - 1 y7 = 0
 dummy5_length: - 1 dz5 + 1 z7 >= 1
 dummy6_on_f5: 1 dx6 - 1 x4 = 0
 dummy6_line_y: 1 dy6 - 1 y6 = 0
 dummy6_line_z: 1 dz6 - 1 z6 = 0
 dummy6_length: - 1 dx6 + 1 x6 >= 1
 dummy7_on_f5: 1 dx7 - 1 x4 = 0
 dummy7_line_y: 1 dy7 - 1 y7 = 0
 dummy7_line_z: 1 dz7 - 1 z7 = 0
 dummy7_length: - 1 dx7 + 1 x7 >= 1
Bounds
 x0 free
 y0 free
 z0 free
 x1 free
 y1 free
 z1 free
 x2 free
 y2 free
 z2 free
 x3 free
 y3 free
 z3 free
 x4 free
 y4 free
 z4 free
 x5 free
 y5 free
 z5 free
 x6 free
 y6 free
 z6 free
 x7 free
 y7 free
 z7 free
 x8 free
 y8 free
 z8 free
 x9 free
 y9 free
 z9 free
 x10 free
 y10 free
 z10 free
 x11 free
 y11 free
 z11 free
 x12 free
 y12 free
 z12 free
 x13 free
 y13 free
 z13 free
 x14 free
 y14 free
 z14 free
 x15 free
 y15 free
 z15 free
 dx0 free
 dy0 free
 dz0 free
 dx1 free
 dy1 free
 dz1 free
 dx2 free
 dy2 free
 dz2 free
 dx3 free
 dy3 free
 dz3 free
 dx4 free
 dy4 free
 dz4 free
 dx5 free
 dy5 free
 dz5 free
 dx6 free
 dy6 free
 dz6 free
 dx7 free
 dy7 free
 dz7 free
 __constant = 1
Generals
 x0 y0 z0 x1 y1 z1 x2 y2 z2 x3
 y3 z3 x4 y4 z4 x5 y5 z5 x6 y6
 z6 x7 y7 z7 x8 y8 z8 x9 y9 z9
 x10 y10 z10 x11 y11 z11 x12 y12 z12 x13
 y13 z13 x14 y14 z14 x15 y15 z15 dx0 dy0
 dz0 dx1 dy1 dz1 dx2 dy2 dz2 dx3 dy3 dz3
 dx4 dy4 dz4 dx5 dy5 dz5 dx6 dy6 dz6 dx7
 dy7 dz7
 __constant
End
