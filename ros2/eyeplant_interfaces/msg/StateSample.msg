float64 t_ms
float64[3] r        # eye in head, half-radians
float64[3] w        # head-frame angular velocity, rad/s
float64[6] tension  # N (zero where a cable is slack)
bool slack
