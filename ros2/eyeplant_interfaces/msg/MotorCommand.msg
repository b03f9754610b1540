# /eyeplant/robot/motor_command: best effort, keep last 1, 1 kHz.
uint64 sequence_number  # per writer, +1 per command: gaps are missed commands
int64 stamp_ns          # when it was sent (CLOCK_REALTIME)
float64[6] u            # motor angles, rad, order IR MR SR LR IO SO (absolute)
