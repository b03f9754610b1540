# /eyeplant/robot/control: reliable, keep all.
int32 ROBOT_CONTROL_ESTOP=0
int32 ROBOT_CONTROL_RESET=1
int32 ROBOT_CONTROL_HOLD=2
int32 command
uint64 sequence_number
int64 stamp_ns
