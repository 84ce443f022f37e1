# rtplan_msgs/StopLine: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.
# A stop line on the reference path, closed from t_lo to t_hi after the stamp (rtplan::StopLine).

float64 s_m  # [m]
float64 t_lo_s  # [s]
float64 t_hi_s  # [s], >= t_lo_s
