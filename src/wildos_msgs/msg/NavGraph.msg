# The navigation graph G^nav_t = (V_t, E_t) (paper Sec. IV-B, Algorithms 1-5).
# The scored graph (ScoredNavGraph) carries this message unchanged plus, per
# frontier node id, N_bins heading scores and the distance D at which they were set.
std_msgs/Header header            # frame: the fixed frame (map or odom); stamp: the local map's
NavGraphNode[] nodes
NavGraphEdge[] edges              # each undirected edge once
bool has_nearest_node
uint32 nearest_node_id            # the node nearest the robot (valid iff has_nearest_node)
geometry_msgs/Point robot_position
