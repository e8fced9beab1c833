\ hand-written
Minimize
 obj: 2 x + [ 2 x ^2 - 4 x * y + 2 y ^2 + 2 z ^2 ] / 2 + 3 __constant
Subject To
 c1: x - y >= 1
 c2: x + y + z <= 10
 c3: z - x = -2
Bounds
 -5 <= x <= 5
 -5 <= y <= 5
 -5 <= z <= 5
 __constant = 1
Generals
 x y z + 0.20000000000000001 x4 ^2 + 0.20000000000000001 y4 ^2 + 0.20000000000000001 z4 ^2 + 0.20000000000000001 x5 ^2
    + 0.20000000000000001 y5 ^2 + 0.20000000000000001 z5 ^2 + 0.20000000000000001 x6 ^2 + 0.20000000000000001 y6 ^2 + 0.20000000000000001 z6 ^2 + 0.20000000000000001 x7 ^2 + 0.20000000000000001 y7 ^2 + 0.28000000000000001 z7 ^2
    + 0.20000000000000001 x8 ^2 + 0.20000000000000001 y8 ^2 + 0.20000000000000001 z8 ^2 + 0.20000000000000001 x9 ^2 + 0.20000000000000001 y9 ^2 + 0.20000000000000001 z9 ^2ÿÿÿÿ.20000000000000001 x10 ^2 + 0.20000000000000001 y10 ^2
    + 0.20000000000000001 z10 ^2 + 0.2 000000000000001 x11 ^2 + 0.20000000000000001 y11 ^2 + 0.20000000000000001 z11 ^2 + 0.20000000000000001 x128 - 1 z9 = 0
 length_e13: - 1 y9 + 1 y8 >= 1
 collinear_e14_x: 1 x9 - 1 x7 = 0[ collinear_e14_y: 1 y9 - 1 y7 = 0
 length_e14: - 1 z7 + 1 z9 >= 1
 collinear_e15_x: 1 x11 - 1 x10 = 0
 collinear_e15_z: 1 z11 - 1 z10 = 0
 length_e15: 1 y10 - 1 y11 >= 1
 collinear_e16_y: 1 e19_y: 1 y13 - 1 y14 = 0
 length_e19: 1 z14 - 1 z13 >= 1
 collinear_e20_x: 1 x12 - 1 x15 = 0
 collinear_e20_y: 1 y12 - 1 y15 = 0
 length_e20: 1 z15 - 1 z12 >= 1
 collinear_e21_x: 1 x14 - 1 x15 = 0
 collinear_e21_z: 1 z14 - 1 z15 = 0
 length_e21: - 1 y15 + 1 y14 >= 1
 collinear_e22_y: 1 y6 - 1 y14 =inf 0
 collinear_e22_z: 1 z6 - 1 z14 = 0
 length_e22: 1 x14 - 1 x6 >= 1
 collinear_e23_y: 1 y15 - 1 y7 = 0 collinear_e23_z: 1 z15 - 1 z7 = 0
 length_e23: - 1 x7 + 1 x15 >= 1
 plane_f0_c3: 1 x3 - 1 x0 = 0
 plane_f0_c2: 1 x2 - 1 x0 = 0
 plane_f0_c1: 1 x1 - 1 x0 = 0
 plane_f1_c2: 1 y2 - 1 y1 = 0
 plane_f1_c4: 1 y4 - 1 y1 = 0
 plane_f1_c10: 1 y10 - 1 y1 = 0
 plane_f1_c8: 1 y8 - 1 y1 = 0
 plane_f1_c6: 1 y6 - 1 y1 = 0
 plane_f1_c14: 1 y14 - 1. y1 = 0
 plane_f1_c13: 1 y13 - 1 y1 = 0se
 plane_f2_c12: 1 y12 - 1 y0 = 0
 plane_f2_c15: 1 y15 - 1 y0 = 0
 plane_f2_c7: 1 y7 - 1 y0 = 0
 plane_f2_c9: 1 y9 - 1 y0 = 0
 plane_f2_c11: 1 y11 - 1 y0 y14__constant
End
