# What one message cost a stage (every WildOS nodelet publishes it on ~compute_time,
# one per message it processed; wildos_core ComputeTimer).
std_msgs/Header header   # stamp: the processed message's (sim time in a mission)
string stage             # navgraph | explorfm | scoring | triangulation | planner
float64 wall_ms          # wall time of the work, waits for TF or a lock excluded where the stage can
float64 cpu_ms           # CPU time of the handling thread (a library's worker threads not included)
