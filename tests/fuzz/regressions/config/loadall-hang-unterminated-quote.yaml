,orizon:
  steps: [1, 2]
  dt: "fashor