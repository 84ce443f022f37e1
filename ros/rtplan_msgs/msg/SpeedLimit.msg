# rtplan_msgs/SpeedLimit: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.
# A posted speed limit on the stretch s_lo <= s < s_hi of the reference path, on the band d_lo <= d < d_hi across it (rtplan::SpeedLimit).

float64 s_lo_m  # [m]
float64 s_hi_m  # [m], > s_lo_m
float64 v_mps  # the limit [m/s]
float64 d_lo_m  # the band's right edge [m]; -inf: the whole width to the right
float64 d_hi_m  # its left edge [m], > d_lo_m; +inf: the whole width to the left
