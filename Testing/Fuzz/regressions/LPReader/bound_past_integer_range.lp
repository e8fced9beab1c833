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
 __constant = 9999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999991
Generals
 x y z __constant
End
