# A frontier node as an exit of the planner's search (wildos_planner): its cost terms.
uint32 id                       # node id
geometry_msgs/Point position    # the node's, in the fixed frame
int32 bin                       # j: the heading bin toward the goal
float64 score                   # s_i^(j) used (s_def when unscored)
float64 z                       # z(s) = 1 - alpha log(s + epsilon)
float64 safe_distance           # d~(v_i, p_goal) [m]
float64 path_cost               # [m] through the graph from the start node
float64 cost                    # path_cost + z d~
