# S_t(v) and D_t(v) of one frontier node (paper Sec. IV-E): the score of each of the
# N_bins goal headings (bin k centred on world yaw k * 2 pi / N_bins, bin 0 along +x).
uint32 node_id
float32[] scores                     # N_bins values in [0, 1]
float32 distance                     # D: robot-node distance when scored (+inf: default score)
