# WildOS stage 1: navigation graph (paper Sec. IV-B, Table "WildOS System Parameters", A).
# Symbols as in the paper; lengths in metres.
r_f_max: 4.0              # r^f_max: cap on a node's free radius
N_samples: 1000           # N_samples: node samples per update
r_trav: 0.5               # r_trav: obstacle/unknown clearance a new node needs
r_edge: 8.0               # r_edge: longest edge
edge_clearance: 0.3       # obstacle clearance along an edge (half the robot's width)
obstacle_threshold: 0.5   # a known cell whose traversability (1 - occupancy/100) is below this is an obstacle
seed: 0                   # node sampling seed: same seed and maps give the same graph
# Refinements (see README, "Navigation graph"):
require_settled_free_radius: true   # sample only where r^f is set by obstacles or r^f_max, not by unseen space
drop_frontiers_outside_map: false   # literal Algorithm 4 forgets frontiers that leave the rolling map
revalidate_edges: true              # remove edges that the current map shows blocked

# ROS wiring
fixed_frame: map          # REP 105: the graph lives in map (or odom on a robot without localisation)
robot_frame: base_link
tf_timeout: 0.2           # [s] wait for the map's transform at its stamp
max_stamp_ahead: 60.0     # [s] refuse maps stamped further ahead of the clock (one would block all later ones)
expected_resolution: 0.0  # [m] 0 = take the first map's; maps of another resolution are refused
marker_rate: 2.0          # [Hz] rviz markers
explored_circle_range: 25.0  # [m] draw r^e circles of nodes this close to the robot
graph_file: ""            # the graph's file: ~save_graph with an empty path and autosave write it
load_graph: false         # load graph_file at start (continue a mission with its memory); a file that
                          # fails to load, or exists while this is false, is never overwritten
graph_dir: ""             # ~save_graph writes only inside this folder ("" = graph_file's folder)
autosave_period: 30.0     # [s, wall time] save to graph_file this often (when changed) and at shutdown; 0 = off
