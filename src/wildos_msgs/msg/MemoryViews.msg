# The visual memory's answer to a query (wildos_core/memory/retrospective_query.h): the
# remembered bearing rays of its best confident candidate, for the triangulation to take
# as views (goal source "memory"). Published by ExploRFMNodelet when a query arrives.
std_msgs/Header header              # frame: the fixed frame of the rays
string query                        # the query these rays answer (as in VisionMaps.query)
geometry_msgs/Point[] origins       # camera centres
geometry_msgs/Vector3[] directions  # unit bearings through the remembered regions
float32[] similarities              # cosine of each entry with the query
float64[] stamps                    # [s] when each was seen
geometry_msgs/Point candidate       # the memory's own estimate (the same rays, the same estimator)
