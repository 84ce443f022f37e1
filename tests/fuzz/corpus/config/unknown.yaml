sampling:
  unknown_key: 3
