# One planning cycle explained (wildos_planner; also a line of decisions.jsonl): what was
# chosen, what came second, and the turning points against the cycle before.
std_msgs/Header header          # stamp: the graph's it planned on; frame_id: the fixed frame
geometry_msgs/Point robot
geometry_msgs/Point goal
geometry_msgs/Point local_goal
string goal_source              # g0 | g0_search | triangulation | lidar | estimate
string status                   # the planner's status
bool has_chosen
FrontierChoice chosen
bool has_runner_up
FrontierChoice runner_up        # the best exit at least 10 m from the chosen one
bool held_by_commitment         # the commitment kept the previous frontier
uint32[] blacklisted            # frontier nodes blacklisted in this cycle
geometry_msgs/Point[] rejected_goals  # goal estimates given up in this cycle
bool first                      # the first decision
bool frontier_switch            # another frontier than last cycle's (beyond 10 m)
bool goal_switch                # another goal or goal source
bool reversal                   # the local goal turned back (> 120 degrees)
string why                      # the cause of a switch or reversal
