# Cross-modal frontier scoring (paper Sec. IV-E, Algorithm 8, Eqs. 9-13; Table I, D),
# with the authors' refinements (REFERENCE-NOTES.md), each a parameter.
N_bins: 16                 # N_bins: goal-heading bins (bin k centred on world yaw k * 360 / N_bins)
d_score_max: 9.0           # d^score_max [m]: frontier nodes farther from the robot are not scored
tau_trav: 0.9              # tau_trav: a pixel is passable for the MCIP iff T_vis > tau_trav
tau_front: 0.6             # tau_front: F_conf = F_vis where F_vis > tau_front, else 0
epsilon: 0.001             # epsilon of the MCIP step weight 1 / (T_vis + epsilon)
s_def: 0.3                 # s_def: score of a frontier node never seen by a camera
# Authors' refinements
tau_front_trav: 0.9        # F_conf = 0 where T_vis < this (0 disables)
frontier_opening: 0.021    # opening of F_conf, fraction of the image width (20 px at 960; 0 disables)
s_def_sigma_deg: 80.0      # default score as a Gaussian around the node's frontier heading (0: flat)
r_removed: 0.75            # [m] frontier nodes this close to a blacklisted one score 0
keep_left_frontiers: true  # keep scores per node id when its frontier flag flickers (false: literal Alg. 8)
footprint_radius: 3.0      # [m] a node this near the robot that no camera sees (under it) is scored from each camera's bottom-centre pixel (0: only projected nodes, Alg. 8)
inherit_radius: 5.0        # [m] a new frontier node no camera has scored yet takes the nearest scored node's scores this close (0: s_def, Alg. 8)
fuse_views: true           # a node's scores: the 1/d-weighted mean over the views that scored it (false: the nearest view's)
# Speed (FrontierScorer): MCIP on blocks of 1/downscale px, exact re-scoring where thin gaps decide
downscale: 0.25
gap_tolerance: 0.01
# Inputs
node_height: 0.0           # [m] nodes' height above the robot's base (graph nodes are 2D, on the ground)
max_vision_age: 2.0        # [s] vision maps older than this (to the graph's stamp) are not used
clock_jump_tolerance: 1.0  # [s] vision maps stamped this much before the last used: the clock jumped back (bag loop)
