# A rotation vector (half-radians, Euler-Rodrigues) or any 3-vector; head frame x forward, y left, z up.
float64 x
float64 y
float64 z
