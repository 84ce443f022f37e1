# rtplan_msgs/SpeedLimit: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.
# A posted speed limit on the stretch s_lo <= s < s_hi of the reference path (rtplan::SpeedLimit).

float64 s_lo_m  # [m]
float64 s_hi_m  # [m], > s_lo_m
float64 v_mps  # the limit [m/s]
