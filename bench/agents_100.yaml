# 100 candidates per cycle (4 end times x 5 lateral offsets x 5 end speeds): issue 24's
# throughput case, 50 agents at 100 candidates each, `rtplan sim --agents all --config
# bench/agents_100.yaml` (README, multi-agent closed loop).
sampling:
  t_count: 4
  d_count: 5
  v_count: 5
