# bench/instruction_table.sh's worst-case row without pruning ("no free candidate, prune: false"):
# every candidate evaluated before the lazy checks, as before collision.prune.
collision:
  prune: false
