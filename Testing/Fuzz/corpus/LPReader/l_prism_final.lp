\ PolycubeLayout step final
\ 48 integer variables, 106 rows, 0 pair terms; objective constant 11776
Minimize
 obj: - 32 y1 - 32 x2 - 32 y2 - 32 z2 - 32 x3 - 32 z3 - 32 x4 - 32 y4
    - 64 z4 - 32 x5 - 64 z5 - 32 y6 - 64 z6 - 64 z7 - 64 x8 - 64 x9
    - 32 y9 - 64 x10 - 32 y10 - 32 z10 - 64 x11 - 32 z11 + 11776 __constant + [ 2 x0 ^2 + 2 y0 ^2 + 2 z0 ^2 + 2 x1 ^2 + 2 y1 ^2 + 2 z1 ^2 + 2 x2 ^2 + 2 y2 ^2
    + 2 z2 ^2 + 2 x3 ^2 + 2 y3 ^2 + 2 z3 ^2 + 2 x4 ^2 + 2 y4 ^2 + 2 z4 ^2 + 2 x5 ^2
    + 2 y5 ^2 + 2 z5 ^2 + 2 x6 ^2 + 2 y6 ^2 + 2 z6 ^2 + 2 x7 ^2 + 2 y7 ^2 + 2 z7 ^2
    + 2 x8 ^2 + 2 y8 ^2 + 2 z8 ^2 + 2 x9 ^2 + 2 y9 ^2 + 2 z9 ^2 + 2 x10 ^2 + 2 y10 ^2
    + 2 z10 ^2 + 2 x11 ^2 + 2 y11 ^2 + 2 z11 ^2 ] / 2
Subject To
 collinear_e0_x: 1 x1 - 1 x0 = 0
 collinear_e0_z: 1 z1 - 1 z0 = 0
 length_e0: - 1 y0 + 1 y1 >= 1
 collinear_e1_x: 1 x0 - 1 x7 = 0
 collinear_e1_y: 1 y0 - 1 y7 = 0
 length_e1: 1 z7 - 1 z0 >= 1
 collinear_e2_x: 1 x1 - 1 x6 = 0
 collinear_e2_y: 1 y1 - 1 y6 = 0
 length_e2: 1 z6 - 1 z1 >= 1
 collinear_e3_y: 1 y0 - 1 y8 = 0
 collinear_e3_z: 1 z0 - 1 z8 = 0
 length_e3: 1 x8 - 1 x0 >= 1
 collinear_e4_y: 1 y1 - 1 y9 = 0
 collinear_e4_z: 1 z1 - 1 z9 = 0
 length_e4: 1 x9 - 1 x1 >= 1
 collinear_e5_x: 1 x3 - 1 x2 = 0
 collinear_e5_z: 1 z3 - 1 z2 = 0
 length_e5: 1 y2 - 1 y3 >= 1
 collinear_e6_x: 1 x2 - 1 x4 = 0
 collinear_e6_y: 1 y2 - 1 y4 = 0
 length_e6: 1 z4 - 1 z2 >= 1
 collinear_e7_x: 1 x4 - 1 x5 = 0
 collinear_e7_z: 1 z4 - 1 z5 = 0
 length_e7: - 1 y5 + 1 y4 >= 1
 collinear_e8_x: 1 x5 - 1 x3 = 0
 collinear_e8_y: 1 y5 - 1 y3 = 0
 length_e8: - 1 z3 + 1 z5 >= 1
 collinear_e9_x: 1 x7 - 1 x6 = 0
 collinear_e9_z: 1 z7 - 1 z6 = 0
 length_e9: 1 y6 - 1 y7 >= 1
 collinear_e10_y: 1 y6 - 1 y4 = 0
 collinear_e10_z: 1 z6 - 1 z4 = 0
 length_e10: 1 x4 - 1 x6 >= 1
 collinear_e11_y: 1 y5 - 1 y7 = 0
 collinear_e11_z: 1 z5 - 1 z7 = 0
 length_e11: - 1 x7 + 1 x5 >= 1
 collinear_e12_x: 1 x8 - 1 x9 = 0
 collinear_e12_z: 1 z8 - 1 z9 = 0
 length_e12: 1 y9 - 1 y8 >= 1
 collinear_e13_x: 1 x9 - 1 x10 = 0
 collinear_e13_y: 1 y9 - 1 y10 = 0
 length_e13: 1 z10 - 1 z9 >= 1
 collinear_e14_x: 1 x10 - 1 x11 = 0
 collinear_e14_z: 1 z10 - 1 z11 = 0
 length_e14: - 1 y11 + 1 y10 >= 1
 collinear_e15_x: 1 x11 - 1 x8 = 0
 collinear_e15_y: 1 y11 - 1 y8 = 0
 length_e15: - 1 z8 + 1 z11 >= 1
 collinear_e16_y: 1 y2 - 1 y10 = 0
 collinear_e16_z: 1 z2 - 1 z10 = 0
 length_e16: 1 x10 - 1 x2 >= 1
 collinear_e17_y: 1 y11 - 1 y3 = 0
 collinear_e17_z: 1 z11 - 1 z3 = 0
 length_e17: - 1 x3 + 1 x11 >= 1
 plane_f0_c7: 1 x7 - 1 x0 = 0
 plane_f0_c6: 1 x6 - 1 x0 = 0
 plane_f0_c1: 1 x1 - 1 x0 = 0
 plane_f1_c6: 1 y6 - 1 y1 = 0
 plane_f1_c4: 1 y4 - 1 y1 = 0
 plane_f1_c2: 1 y2 - 1 y1 = 0
 plane_f1_c10: 1 y10 - 1 y1 = 0
 plane_f1_c9: 1 y9 - 1 y1 = 0
 plane_f2_c8: 1 y8 - 1 y0 = 0
 plane_f2_c11: 1 y11 - 1 y0 = 0
 plane_f2_c3: 1 y3 - 1 y0 = 0
 plane_f2_c5: 1 y5 - 1 y0 = 0
 plane_f2_c7: 1 y7 - 1 y0 = 0
 plane_f3_c1: 1 z1 - 1 z0 = 0
 plane_f3_c9: 1 z9 - 1 z0 = 0
 plane_f3_c8: 1 z8 - 1 z0 = 0
 plane_f4_c4: 1 x4 - 1 x2 = 0
 plane_f4_c5: 1 x5 - 1 x2 = 0
 plane_f4_c3: 1 x3 - 1 x2 = 0
 plane_f5_c6: 1 z6 - 1 z4 = 0
 plane_f5_c7: 1 z7 - 1 z4 = 0
 plane_f5_c5: 1 z5 - 1 z4 = 0
 plane_f6_c9: 1 x9 - 1 x8 = 0
 plane_f6_c10: 1 x10 - 1 x8 = 0
 plane_f6_c11: 1 x11 - 1 x8 = 0
 plane_f7_c3: 1 z3 - 1 z2 = 0
 plane_f7_c11: 1 z11 - 1 z2 = 0
 plane_f7_c10: 1 z10 - 1 z2 = 0
 aligned_p1_y: 1 y0 - 1 y3 = 0
 aligned_p4_y: 1 y1 - 1 y2 = 0
 kept_k0_y: 1 y0 - 1 y3 = 0
 kept_k1_y: 1 y1 - 1 y2 = 0
 halfspace_p1_a: 8 x0 + 8 z0 <= 127
 halfspace_p1_b: 8 x3 + 8 z3 >= 129
 halfspace_p4_a: 8 x1 + 8 z1 <= 127
 halfspace_p4_b: 8 x2 + 8 z2 >= 129
 dummy0_on_f3: 1 dz0 - 1 z0 = 0
 dummy0_line_x: 1 dx0 - 1 x2 = 0
 dummy0_line_y: 1 dy0 - 1 y2 = 0
 dummy0_length: - 1 dz0 + 1 z2 >= 1
 dummy1_on_f3: 1 dz1 - 1 z0 = 0
 dummy1_line_x: 1 dx1 - 1 x3 = 0
 dummy1_line_y: 1 dy1 - 1 y3 = 0
 dummy1_length: - 1 dz1 + 1 z3 >= 1
 dummy2_on_f0: 1 dx2 - 1 x0 = 0
 dummy2_line_y: 1 dy2 - 1 y2 = 0
 dummy2_line_z: 1 dz2 - 1 z2 = 0
 dummy2_length: - 1 dx2 + 1 x2 >= 1
 dummy3_on_f0: 1 dx3 - 1 x0 = 0
 dummy3_line_y: 1 dy3 - 1 y3 = 0
 dummy3_line_z: 1 dz3 - 1 z3 = 0
 dummy3_length: - 1 dx3 + 1 x3 >= 1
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
 __constant = 1
Generals
 x0 y0 z0 x1 y1 z1 x2 y2 z2 x3
 y3 z3 x4 y4 z4 x5 y5 z5 x6 y6
 z6 x7 y7 z7 x8 y8 z8 x9 y9 z9
 x10 y10 z10 x11 y11 z11 dx0 dy0 dz0 dx1
 dy1 dz1 dx2 dy2 dz2 dx3 dy3 dz3
 __constant
End
