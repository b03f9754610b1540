# /eyeplant/robot/eye_state: best effort, keep last 1, 1 kHz.
uint64 sequence_number   # per bridge, +1 per state
int64 stamp_ns           # when the robot measured it
uint64 command_sequence  # the last command the robot had applied (0: none yet)
int64 command_stamp_ns   # its stamp
float64[3] r             # eye orientation, half-radians
float64[3] w             # angular velocity, rad/s
float64[6] motor         # measured motor angles, rad
bool has_tension
float64[6] tension       # N, where the robot measures them
