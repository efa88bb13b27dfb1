# The scored navigation graph G^score_t = (V_t, E_t, S_t, D_t) (paper Sec. IV-E):
# the navigation graph unchanged plus the scores of its frontier nodes.
NavGraph graph
FrontierNodeScores[] scores
uint32 n_bins
