Minimize
 obj: [ 2 a ^2 ] / 2
Subject To
 r1: a >= 3
 r2: a <= 2
Bounds
 -10 <= a <= 10
Generals
 a
End
