# rtplan_msgs/GoalSlice: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.
# One slice of the goal region: the offsets inside the goal at one arc length.

float64 d_lo_m  # rightmost offset inside the goal [m]
float64 d_hi_m  # leftmost offset [m]
