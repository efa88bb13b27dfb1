# One node v_i of the navigation graph (paper Sec. IV-B).
uint32 id                                # persistent: never reused within a mission
geometry_msgs/Point position             # in the graph's header.frame_id, on the ground plane
float32 free_radius                      # r^f_i [m]: distance to the nearest obstacle or unknown cell, <= r^f_max
float32 explored_radius                  # r^e_i [m]: how far around the node has been observed
bool is_frontier                         # true iff frontier_points is not empty
geometry_msgs/Point32[] frontier_points  # unknown cells at the free/unknown boundary this node sees [m]
