horizon:
  steps: [1, 2]
  dt: "fast"
