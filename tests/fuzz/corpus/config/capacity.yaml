sampling:
  t_count: 16
  v_count: 9
