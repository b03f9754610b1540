# eyeplant-server --ros2 publishes this on /eyeplant/status (reliable, transient local, one writer per server).
string<=64 server_id
string<=32 version
string<=64 partition       # where this server takes eyeplant's own (non-ROS) requests
string<=32 plant_hash
string<=32 surrogate_hash
string<=128 capabilities   # e.g. "plan:linear,narx step:physics,surrogate ros2"
int32 workers
int32 queued
int32 in_flight
uint64 served
uint64 sessions
uint32 clients
PlantHeld[<=16] plants
