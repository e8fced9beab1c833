\ PolycubeLayout step step1
\ 24 integer variables, 54 rows, 0 pair terms; objective constant 1228.8
Minimize
 obj: - 6.4000000000000004 x0 - 6.4000000000000004 x1 - 6.4000000000000004 y1 - 6.4000000000000004 x2 - 6.4000000000000004 y2 - 6.4000000000000004 z2 - 6.4000000000000004 x3 - 6.4000000000000004 z3
    - 6.4000000000000004 y5 - 6.4000000000000004 y6 - 6.4000000000000004 z6 - 6.4000000000000004 z7 + 1228.8 __constant + [ 0.20000000000000001 x0 ^2 + 0.20000000000000001 y0 ^2 + 0.20000000000000001 z0 ^2 + 0.20000000000000001 x1 ^2 + 0.20000000000000001 y1 ^2 + 0.20000000000000001 z1 ^2 + 0.20000000000000001 x2 ^2 + 0.20000000000000001 y2 ^2
    + 0.20000000000000001 z2 ^2 + 0.20000000000000001 x3 ^2 + 0.20000000000000001 y3 ^2 + 0.20000000000000001 z3 ^2 + 0.20000000000000001 x4 ^2 + 0.20000000000000001 y4 ^2 + 0.20000000000000001 z4 ^2 + 0.20000000000000001 x5 ^2
    + 0.20000000000000001 y5 ^2 + 0.20000000000000001 z5 ^2 + 0.20000000000000001 x6 ^2 + 0.20000000000000001 y6 ^2 + 0.20000000000000001 z6 ^2 + 0.20000000000000001 x7 ^2 + 0.20000000000000001 y7 ^2 + 0.20000000000000001 z7 ^2 ] / 2
Subject To
 collinear_e0_x: 1 x0 - 1 x1 = 0
 collinear_e0_z: 1 z0 - 1 z1 = 0
 length_e0: 1 y1 - 1 y0 >= 1
 collinear_e1_x: 1 x1 - 1 x2 = 0
 collinear_e1_y: 1 y1 - 1 y2 = 0
 length_e1: 1 z2 - 1 z1 >= 1
 collinear_e2_x: 1 x2 - 1 x3 = 0
 collinear_e2_z: 1 z2 - 1 z3 = 0
 length_e2: - 1 y3 + 1 y2 >= 1
 collinear_e3_x: 1 x3 - 1 x0 = 0
 collinear_e3_y: 1 y3 - 1 y0 = 0
 length_e3: - 1 z0 + 1 z3 >= 1
 collinear_e4_x: 1 x7 - 1 x6 = 0
 collinear_e4_z: 1 z7 - 1 z6 = 0
 length_e4: 1 y6 - 1 y7 >= 1
 collinear_e5_x: 1 x6 - 1 x5 = 0
 collinear_e5_y: 1 y6 - 1 y5 = 0
 length_e5: - 1 z5 + 1 z6 >= 1
 collinear_e6_x: 1 x5 - 1 x4 = 0
 collinear_e6_z: 1 z5 - 1 z4 = 0
 length_e6: - 1 y4 + 1 y5 >= 1
 collinear_e7_x: 1 x4 - 1 x7 = 0
 collinear_e7_y: 1 y4 - 1 y7 = 0
 length_e7: 1 z7 - 1 z4 >= 1
 collinear_e8_y: 1 y6 - 1 y2 = 0
 collinear_e8_z: 1 z6 - 1 z2 = 0
 length_e8: 1 x2 - 1 x6 >= 1
 collinear_e9_y: 1 y1 - 1 y5 = 0
 collinear_e9_z: 1 z1 - 1 z5 = 0
 length_e9: - 1 x5 + 1 x1 >= 1
 collinear_e10_y: 1 y3 - 1 y7 = 0
 collinear_e10_z: 1 z3 - 1 z7 = 0
 length_e10: - 1 x7 + 1 x3 >= 1
 collinear_e11_y: 1 y4 - 1 y0 = 0
 collinear_e11_z: 1 z4 - 1 z0 = 0
 length_e11: 1 x0 - 1 x4 >= 1
 plane_f0_c1: 1 x1 - 1 x0 = 0
 plane_f0_c2: 1 x2 - 1 x0 = 0
 plane_f0_c3: 1 x3 - 1 x0 = 0
 plane_f1_c7: 1 x7 - 1 x4 = 0
 plane_f1_c6: 1 x6 - 1 x4 = 0
 plane_f1_c5: 1 x5 - 1 x4 = 0
 plane_f2_c5: 1 y5 - 1 y1 = 0
 plane_f2_c6: 1 y6 - 1 y1 = 0
 plane_f2_c2: 1 y2 - 1 y1 = 0
 plane_f3_c3: 1 y3 - 1 y0 = 0
 plane_f3_c7: 1 y7 - 1 y0 = 0
 plane_f3_c4: 1 y4 - 1 y0 = 0
 plane_f4_c6: 1 z6 - 1 z2 = 0
 plane_f4_c7: 1 z7 - 1 z2 = 0
 plane_f4_c3: 1 z3 - 1 z2 = 0
 plane_f5_c4: 1 z4 - 1 z0 = 0
 plane_f5_c5: 1 z5 - 1 z0 = 0
 plane_f5_c1: 1 z1 - 1 z0 = 0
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
 __constant = 1
Generals
 x0 y0 z0 x1 y1 z1 x2 y2 z2 x3
 y3 z3 x4 y4 z4 x5 y5 z5 x6 y6
 z6 x7 y7 z7
 __constant
End
