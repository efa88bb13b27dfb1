# What the global planner decided at one planning cycle (wildos_planner).
std_msgs/Header header          # stamp: the graph's it planned on
string status                   # exact_solution | approximate_solution | no_solution | exhausted |
                                # goal_reached | invalid_problem | timeout | waiting_for_goal
string planner                  # the plugin's name
string goal_source              # "estimate" (triangulated or LiDAR), "g0" (prior) or "g0_search" (g0
                                # reached without an estimate: its frontiers are explored)
geometry_msgs/Point goal
bool has_chosen_frontier
uint32 chosen_frontier          # node id of the frontier the path leads to
float64 cost                    # total cost of the path to the auxiliary goal node
uint32 frontier_nodes
uint32[] blacklisted            # frontier node ids the robot failed to reach
float64 planning_time_ms
