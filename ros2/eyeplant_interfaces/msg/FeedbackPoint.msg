# A trajectory point played with feedback: the planned state and the gain on the tracking error (u = point - K dx).
float64[3] r
float64[3] w
float64[36] k
