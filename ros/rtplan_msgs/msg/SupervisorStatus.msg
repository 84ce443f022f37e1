# rtplan_msgs/SupervisorStatus: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.
# The supervisor's state each cycle (stamp = the ego state's).

std_msgs/Header header
uint8 state  # 0 NORMAL, 1 FALLBACK, 2 MRM_OPERATING, 3 MRM_SUCCEEDED, 4 MRM_FAILED
string<=23 state_name
string<=127 reason  # why the last switch happened
uint8 primary_check  # rtplan::VerifyCheck of the primary this cycle (0: passed)
string<=23 primary_check_name
int32 primary_index  # point of the failed check, -1 none
int8 rtplan_status  # rtplan's own plan: rtplan::PlanStatus
uint64 cycle
uint64 switches  # state changes since the start
uint32 primary_failures  # cycles whose primary failed a check
float64 cycle_time_us  # verification and rtplan's own planning [us]
