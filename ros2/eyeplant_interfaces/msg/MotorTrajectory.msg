# /eyeplant/robot/trajectory: reliable, keep all; one point per bridge period, played on the bridge's clock.
uint64 id
uint64 first_sequence
int64 stamp_ns
int32 lead_ms
float64 period_ms
MotorAngles[<=20000] points
FeedbackPoint[<=20000] feedback
